#include "bench/route/bgl_dijkstra.h"

#include <limits>
#include <utility>
#include <vector>

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/property_map/property_map.hpp>

namespace placegraph::bench {
namespace {

struct Weight {
  double weight = 0;
};
using Graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, Weight>;
using Vertex = boost::graph_traits<Graph>::vertex_descriptor;

struct Reached {};  // thrown to stop the search at the target

class StopAt : public boost::default_dijkstra_visitor {
 public:
  explicit StopAt(Vertex target) : target_(target) {}
  void examine_vertex(Vertex v, const Graph&) const {
    if (v == target_) throw Reached{};
  }

 private:
  Vertex target_;
};

}  // namespace

struct BglDijkstra::Impl {
  Graph graph;
  std::vector<double> distance;
  std::vector<Vertex> predecessor;
};

BglDijkstra::BglDijkstra(const GeneratedGraph& g) : impl_(std::make_unique<Impl>()) {
  std::vector<std::pair<Vertex, Vertex>> arcs;
  std::vector<Weight> weights;
  for (const GeneratedEdge& e : g.edges) {
    arcs.push_back({e.a, e.b});
    weights.push_back({e.length_m});
    arcs.push_back({e.b, e.a});
    weights.push_back({e.length_m});
  }
  impl_->graph = Graph(boost::edges_are_unsorted_multi_pass, arcs.begin(), arcs.end(), weights.begin(), g.positions.size());
  impl_->distance.resize(g.positions.size());
  impl_->predecessor.resize(g.positions.size());
}

BglDijkstra::~BglDijkstra() = default;

double BglDijkstra::Distance(uint32_t source, uint32_t target) {
  Graph& g = impl_->graph;
  try {
    boost::dijkstra_shortest_paths(
        g, source,
        boost::predecessor_map(boost::make_iterator_property_map(impl_->predecessor.begin(), boost::get(boost::vertex_index, g)))
            .distance_map(boost::make_iterator_property_map(impl_->distance.begin(), boost::get(boost::vertex_index, g)))
            .weight_map(boost::get(&Weight::weight, g))
            .visitor(StopAt(target)));
  } catch (const Reached&) {
    // Stopped at the target: its distance is final.
  }
  return impl_->distance[target];
}

}  // namespace placegraph::bench
