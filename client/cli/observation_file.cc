#include "client/cli/observation_file.h"

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <sstream>

#include "client/cli/json_writer.h"
#include "client/json/json_value.h"
#include "service/core/coco_classes.h"
#include "service/core/junction_graph.h"

namespace placegraph::cli {
namespace {

using json::JsonValue;

Status Bad(const std::string& field, const std::string& why) { return InvalidArgument(field + ": " + why); }

// Every key of `object` is one of `known`, so a misspelt field is an error, not silently ignored.
Status OnlyKnownKeys(const JsonValue& object, const std::string& where, std::initializer_list<std::string_view> known) {
  if (object.type() != JsonValue::Type::kObject) return Bad(where.empty() ? "observation" : where, "expected an object");
  for (const auto& [key, value] : object.object()) {
    bool found = false;
    for (std::string_view k : known) found = found || k == key;
    if (!found) return Bad(where.empty() ? key : where + "." + key, "unknown key");
  }
  return Status::Ok();
}

Result<double> Number(const JsonValue& object, const std::string& where, const std::string& key, bool required) {
  const std::string field = where.empty() ? key : where + "." + key;
  if (!object.has(key)) {
    if (required) return Bad(field, "missing");
    return 0.0;
  }
  if (object[key].type() != JsonValue::Type::kNumber) return Bad(field, "expected a number");
  // The request carries floats: a larger number would arrive as infinity (placegraph-fuzz-observation-file).
  if (std::abs(object[key].number()) > std::numeric_limits<float>::max()) return Bad(field, "beyond a float's range");
  return object[key].number();
}

Result<core::JunctionType> Junction(const JsonValue& value, const std::string& field) {
  if (value.type() != JsonValue::Type::kString) return Bad(field, "expected END, T, L, CROSS or NONE");
  std::optional<core::JunctionType> type = core::JunctionTypeFromName(value.string());
  if (!type) return Bad(field, "'" + value.string() + "' is not END, T, L, CROSS or NONE");
  return *type;
}

// A COCO class by name ("door" is not one; "potted plant" is) or by id.
Result<uint16_t> ObjectClass(const JsonValue& value, const std::string& field) {
  if (value.type() == JsonValue::Type::kString) {
    if (std::optional<uint16_t> id = core::CocoClassId(value.string())) return *id;
    return Bad(field, "'" + value.string() + "' is not a COCO class name");
  }
  if (value.type() == JsonValue::Type::kNumber && value.number() >= 0 && value.number() < core::kNumCocoClasses &&
      value.number() == std::floor(value.number())) {
    return static_cast<uint16_t>(value.number());
  }
  return Bad(field, "expected a COCO class name or an id below " + std::to_string(core::kNumCocoClasses));
}

Result<core::ObservedObject> ParseObject(const JsonValue& o, const std::string& where) {
  if (Status s = OnlyKnownKeys(o, where, {"class", "d_n_m", "d_e_m"}); !s.ok()) return s;
  if (!o.has("class")) return Bad(where + ".class", "missing");
  Result<uint16_t> class_id = ObjectClass(o["class"], where + ".class");
  if (!class_id.ok()) return class_id.status();
  Result<double> d_n = Number(o, where, "d_n_m", true);
  if (!d_n.ok()) return d_n.status();
  Result<double> d_e = Number(o, where, "d_e_m", false);
  if (!d_e.ok()) return d_e.status();
  core::ObservedObject object;
  object.class_id = *class_id;
  object.d_n_m = static_cast<float>(*d_n);
  object.d_e_m = static_cast<float>(*d_e);
  return object;
}

Result<core::ObservedStep> ParseStep(const JsonValue& s, const std::string& where) {
  if (Status st = OnlyKnownKeys(s, where, {"junction", "turn_deg", "travelled_m", "objects"}); !st.ok()) return st;
  core::ObservedStep step;
  if (s.has("junction")) {
    Result<core::JunctionType> type = Junction(s["junction"], where + ".junction");
    if (!type.ok()) return type.status();
    step.junction = *type;
  }
  Result<double> travelled = Number(s, where, "travelled_m", true);
  if (!travelled.ok()) return travelled.status();
  Result<double> turn = Number(s, where, "turn_deg", false);
  if (!turn.ok()) return turn.status();
  step.travelled_m = static_cast<float>(*travelled);
  step.turn_rad = static_cast<float>(*turn * std::numbers::pi / 180.0);
  if (s.has("objects")) {
    if (s["objects"].type() != JsonValue::Type::kArray) return Bad(where + ".objects", "expected an array");
    for (size_t i = 0; i < s["objects"].size(); ++i) {
      Result<core::ObservedObject> object = ParseObject(s["objects"][i], where + ".objects[" + std::to_string(i) + "]");
      if (!object.ok()) return object.status();
      step.objects.push_back(*object);
    }
  }
  return step;
}

}  // namespace

Result<core::LocalizeRequest> ParseObservation(std::string_view text) {
  std::optional<JsonValue> doc = JsonValue::Parse(text);
  if (!doc) return InvalidArgument("observation: not valid JSON");
  if (Status s = OnlyKnownKeys(*doc, "", {"robot_id", "first_node_detected", "first_junction", "steps"}); !s.ok()) {
    return s;
  }
  core::LocalizeRequest request;
  if (doc->has("robot_id")) {
    if ((*doc)["robot_id"].type() != JsonValue::Type::kString) return Bad("robot_id", "expected a string");
    request.robot_id = (*doc)["robot_id"].string();
  }
  if (doc->has("first_node_detected")) {
    if ((*doc)["first_node_detected"].type() != JsonValue::Type::kBool) return Bad("first_node_detected", "expected true or false");
    request.first_node_detected = (*doc)["first_node_detected"].boolean();
  }
  if (doc->has("first_junction")) {
    Result<core::JunctionType> type = Junction((*doc)["first_junction"], "first_junction");
    if (!type.ok()) return type.status();
    request.first_junction = *type;
  }
  if (request.first_node_detected && request.first_junction == core::JunctionType::kNone) {
    return Bad("first_junction", "needed when first_node_detected is true (END, T, L or CROSS)");
  }
  if (!doc->has("steps") || (*doc)["steps"].type() != JsonValue::Type::kArray) return Bad("steps", "expected an array");
  for (size_t i = 0; i < (*doc)["steps"].size(); ++i) {
    Result<core::ObservedStep> step = ParseStep((*doc)["steps"][i], "steps[" + std::to_string(i) + "]");
    if (!step.ok()) return step.status();
    request.steps.push_back(std::move(*step));
  }
  return request;
}

std::string FormatObservation(const core::LocalizeRequest& request) {
  JsonWriter w;
  w.BeginObject();
  if (!request.robot_id.empty()) w.Field("robot_id", request.robot_id);
  w.Field("first_node_detected", request.first_node_detected);
  if (request.first_junction != core::JunctionType::kNone) {
    w.Field("first_junction", std::string(core::JunctionTypeName(request.first_junction)));
  }
  w.Key("steps").BeginArray();
  for (const core::ObservedStep& step : request.steps) {
    w.BeginObject();
    if (step.junction != core::JunctionType::kNone) w.Field("junction", std::string(core::JunctionTypeName(step.junction)));
    w.Field("turn_deg", step.turn_rad * 180.0 / std::numbers::pi).Field("travelled_m", static_cast<double>(step.travelled_m));
    w.Key("objects").BeginArray();
    for (const core::ObservedObject& o : step.objects) {
      w.BeginObject();
      if (o.class_id < core::kNumCocoClasses) {
        w.Field("class", std::string(core::kCocoClassNames[o.class_id]));
      } else {
        w.Field("class", static_cast<uint64_t>(o.class_id));
      }
      w.Field("d_n_m", static_cast<double>(o.d_n_m)).Field("d_e_m", static_cast<double>(o.d_e_m)).EndObject();
    }
    w.EndArray().EndObject();
  }
  w.EndArray().EndObject();
  return w.str() + "\n";
}

Result<core::LocalizeRequest> ReadObservationFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return InvalidArgument("--observation '" + path + "': cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  Result<core::LocalizeRequest> request = ParseObservation(text.str());
  if (!request.ok()) return InvalidArgument(path + ": " + request.status().message());
  return request;
}

}  // namespace placegraph::cli
