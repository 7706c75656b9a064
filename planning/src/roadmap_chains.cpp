// The search graph of a roadmap: runs of degree-2 vertices contracted into
// chains (roadmap_impl.h), one CSR arc per direction of each chain.

#include "roadmap_impl.h"

#include <algorithm>
#include <limits>

namespace sitesim::planning::detail {
namespace {

// Incident edges per vertex, in edge index order (CSR by hand: offsets + list).
struct Incidence {
  std::vector<int> offset, edge;
  std::size_t degree(std::size_t v) const {
    return static_cast<std::size_t>(offset[v + 1] - offset[v]);
  }
  int at(std::size_t v, std::size_t k) const {
    return edge[static_cast<std::size_t>(offset[v]) + k];
  }
};

Incidence incidence(const Roadmap::Impl& m) {
  Incidence in;
  in.offset.assign(m.vertices.size() + 1, 0);
  for (const RoadmapEdge& e : m.edges) {
    ++in.offset[static_cast<std::size_t>(e.a) + 1];
    ++in.offset[static_cast<std::size_t>(e.b) + 1];
  }
  for (std::size_t v = 0; v < m.vertices.size(); ++v) in.offset[v + 1] += in.offset[v];
  in.edge.resize(2 * m.edges.size());
  std::vector<int> fill(in.offset.begin(), in.offset.end() - 1);
  for (std::size_t i = 0; i < m.edges.size(); ++i) {
    for (const int v : {m.edges[i].a, m.edges[i].b})
      in.edge[static_cast<std::size_t>(fill[static_cast<std::size_t>(v)]++)] = static_cast<int>(i);
  }
  return in;
}

int other_end(const RoadmapEdge& e, int v) { return e.a == v ? e.b : e.a; }

// Walks from junction `from` along edge `first` until the next junction.
void walk(Roadmap::Impl& m, const Incidence& in, const std::vector<bool>& junction, int from,
          int first) {
  Chain c;
  c.vertices.push_back(from);
  c.clearance = std::numeric_limits<double>::infinity();
  const auto id = static_cast<int>(m.chains.size());
  int e = first;
  while (true) {
    const RoadmapEdge& d = m.edges[static_cast<std::size_t>(e)];
    m.chain_of_edge[static_cast<std::size_t>(e)] = id;
    m.place_in_chain[static_cast<std::size_t>(e)] = static_cast<int>(c.edges.size());
    c.edges.push_back(e);
    c.length += d.length;
    c.clearance = std::min(c.clearance, d.clearance);
    const int v = other_end(d, c.vertices.back());
    c.vertices.push_back(v);
    const auto vs = static_cast<std::size_t>(v);
    if (junction[vs]) break;
    e = in.at(vs, 0) == e ? in.at(vs, 1) : in.at(vs, 0);
  }
  m.chains.push_back(std::move(c));
}

void make_csr(Roadmap::Impl& m) {
  std::vector<std::pair<std::size_t, std::size_t>> arcs;
  std::vector<GraphArc> data;
  for (std::size_t i = 0; i < m.chains.size(); ++i) {
    const Chain& c = m.chains[i];
    const auto a = static_cast<std::size_t>(c.vertices.front()),
               b = static_cast<std::size_t>(c.vertices.back());
    if (a == b) continue;
    const GraphArc d{c.length, c.clearance, static_cast<unsigned>(i)};
    arcs.emplace_back(a, b);
    arcs.emplace_back(b, a);
    data.push_back(d);
    data.push_back(d);
  }
  m.graph = Graph(boost::edges_are_unsorted_multi_pass, arcs.begin(), arcs.end(), data.begin(),
                  m.vertices.size());
}

}  // namespace

void build_search_graph(Roadmap::Impl& m) {
  const Incidence in = incidence(m);
  std::vector<bool> junction(m.vertices.size());
  for (std::size_t v = 0; v < m.vertices.size(); ++v) junction[v] = in.degree(v) != 2;
  m.chains.clear();
  m.chain_of_edge.assign(m.edges.size(), -1);
  m.place_in_chain.assign(m.edges.size(), -1);
  auto walk_all_from = [&](std::size_t v) {
    for (std::size_t k = 0; k < in.degree(v); ++k) {
      const int e = in.at(v, k);
      if (m.chain_of_edge[static_cast<std::size_t>(e)] < 0)
        walk(m, in, junction, static_cast<int>(v), e);
    }
  };
  for (std::size_t v = 0; v < m.vertices.size(); ++v) {
    if (junction[v]) walk_all_from(v);
  }
  // What is left are cycles of degree-2 vertices: the smallest vertex of each
  // becomes its junction.
  for (std::size_t v = 0; v < m.vertices.size(); ++v) {
    if (junction[v] || m.chain_of_edge[static_cast<std::size_t>(in.at(v, 0))] >= 0) continue;
    junction[v] = true;
    walk_all_from(v);
  }
  make_csr(m);
}

}  // namespace sitesim::planning::detail
