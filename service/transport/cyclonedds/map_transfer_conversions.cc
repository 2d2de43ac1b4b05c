// Cyclone DDS field copies of the map transfer services: snapshot export, snapshot import and the
// prior layer's import (placegraph export / import / import-grid).
#include "service/transport/cyclonedds/conversions.h"
#include "service/transport/cyclonedds/wire_fields.h"

namespace placegraph::transport::cyclonedds {

using namespace wire;

void ToWire(const core::SnapshotRequest& in, placegraph_msg_SnapshotRequest& out, WireBuffers&) {
  CopyString(in.map_id, out.map_id);
  out.snapshot_id = in.snapshot_id;
  out.chunk_index = in.chunk_index;
}

void FromWire(const placegraph_msg_SnapshotRequest& in, core::SnapshotRequest& out) {
  out = {Text(in.map_id), in.snapshot_id, in.chunk_index};
}

void ToWire(const core::SnapshotReply& in, placegraph_msg_SnapshotReply& out, WireBuffers&) {
  out.snapshot_id = in.snapshot_id;
  out.total_bytes = in.total_bytes;
  out.chunk_count = in.chunk_count;
  out.chunk_index = in.chunk_index;
  Lend(in.chunk, out.chunk);
}

void FromWire(const placegraph_msg_SnapshotReply& in, core::SnapshotReply& out) {
  out.snapshot_id = in.snapshot_id;
  out.total_bytes = in.total_bytes;
  out.chunk_count = in.chunk_count;
  out.chunk_index = in.chunk_index;
  Copy(in.chunk, out.chunk);
}

void ToWire(const core::ImportRequest& in, placegraph_msg_ImportRequest& out, WireBuffers&) {
  CopyString(in.map_id, out.map_id);
  out.upload_id = in.upload_id;
  out.chunk_index = in.chunk_index;
  out.chunk_count = in.chunk_count;
  out.total_bytes = in.total_bytes;
  Lend(in.chunk, out.chunk);
}

void FromWire(const placegraph_msg_ImportRequest& in, core::ImportRequest& out) {
  out.map_id = Text(in.map_id);
  out.upload_id = in.upload_id;
  out.chunk_index = in.chunk_index;
  out.chunk_count = in.chunk_count;
  out.total_bytes = in.total_bytes;
  Copy(in.chunk, out.chunk);
}

void ToWire(const core::ImportReply& in, placegraph_msg_ImportReply& out, WireBuffers&) {
  out.chunks_received = in.chunks_received;
  out.imported = in.imported;
  out.places = in.places;
  out.junctions = in.junctions;
  out.keyframes = in.keyframes;
}

void FromWire(const placegraph_msg_ImportReply& in, core::ImportReply& out) {
  out.chunks_received = in.chunks_received;
  out.imported = in.imported;
  out.places = in.places;
  out.junctions = in.junctions;
  out.keyframes = in.keyframes;
}

void ToWire(const core::ImportPriorRequest& in, placegraph_msg_ImportPriorRequest& out, WireBuffers& buffers) {
  CopyString(in.map_id, out.map_id);
  CopyString(in.source, out.source);
  ToWireEach(in.junctions, out.junctions, buffers, [](const core::PriorJunction& j, placegraph_msg_PriorJunction& w) {
    w.type = ToEnum<placegraph_msg_JunctionType>(j.type);
    w.x = j.x;
    w.y = j.y;
  });
  ToWireEach(in.corridors, out.corridors, buffers, [](const core::PriorCorridor& c, placegraph_msg_PriorCorridor& w) {
    w.from_index = c.from_index;
    w.to_index = c.to_index;
    w.length_m = c.length_m;
    w.width_m = c.width_m;
  });
}

void FromWire(const placegraph_msg_ImportPriorRequest& in, core::ImportPriorRequest& out) {
  out.map_id = Text(in.map_id);
  out.source = Text(in.source);
  FromWireEach(in.junctions, out.junctions, [](const placegraph_msg_PriorJunction& w, core::PriorJunction& j) {
    j = {Enum<core::JunctionType>(w.type), w.x, w.y};
  });
  FromWireEach(in.corridors, out.corridors, [](const placegraph_msg_PriorCorridor& w, core::PriorCorridor& c) {
    c = {w.from_index, w.to_index, w.length_m, w.width_m};
  });
}

void ToWire(const core::ImportPriorReply& in, placegraph_msg_ImportPriorReply& out, WireBuffers&) {
  out.junctions = in.junctions;
  out.corridors = in.corridors;
}

void FromWire(const placegraph_msg_ImportPriorReply& in, core::ImportPriorReply& out) {
  out.junctions = in.junctions;
  out.corridors = in.corridors;
}

}  // namespace placegraph::transport::cyclonedds
