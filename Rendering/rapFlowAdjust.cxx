#include "rapFlowAdjust.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rap
{

namespace
{
double Weight(const RegionGraph& g, const FlowAdjustOptions& o, const RegionGraph::Edge& e)
{
  // Alpha l N with N the mean |d_a . d_b| along the boundary is Alpha times
  // the integral of |d_a . d_b|.
  return o.Alpha * e.Parallel + o.Beta * (g.Area[e.A] + g.Area[e.B]);
}

double Cosine(const RegionGraph& g, int a, int b)
{
  const double na = g.Direction[a].norm(), nb = g.Direction[b].norm();
  if (!(na > 0.0) || !(nb > 0.0))
  {
    return 0.0;
  }
  return std::min(1.0, std::max(-1.0, g.Direction[a].dot(g.Direction[b]) / (na * nb)));
}

int Find(std::vector<int>& parent, int a)
{
  while (parent[a] != a)
  {
    parent[a] = parent[parent[a]];
    a = parent[a];
  }
  return a;
}

// The Ising problem on groups: minimise sum J_ij g_i g_j.
struct Ising
{
  int N = 0;
  std::vector<std::vector<std::pair<int, double>>> Neighbours;

  double Field(int i, const std::vector<int>& g) const
  {
    double f = 0.0;
    for (const auto& nb : this->Neighbours[i])
    {
      f += nb.second * g[nb.first];
    }
    return f;
  }
  double Energy(const std::vector<int>& g) const
  {
    double e = 0.0;
    for (int i = 0; i < this->N; ++i)
    {
      e += g[i] * this->Field(i, g);
    }
    return 0.5 * e;
  }
  // Best single flips until none lowers the energy.
  void LocalSearch(std::vector<int>& g) const
  {
    for (int sweep = 0; sweep < 100 * std::max(this->N, 1); ++sweep)
    {
      int best = -1;
      double bestDelta = -1e-12;
      for (int i = 0; i < this->N; ++i)
      {
        const double delta = -2.0 * g[i] * this->Field(i, g);
        if (delta < bestDelta)
        {
          bestDelta = delta;
          best = i;
        }
      }
      if (best < 0)
      {
        return;
      }
      g[best] = -g[best];
    }
  }
  // All 2^(N-1) assignments with g_0 = +1 (the energy is even), Gray order.
  std::vector<int> Exact() const
  {
    std::vector<int> g(this->N, 1), best = g;
    double energy = this->Energy(g), bestEnergy = energy;
    const unsigned long long count = this->N > 1 ? (1ull << (this->N - 1)) : 1ull;
    for (unsigned long long k = 1; k < count; ++k)
    {
      // The bit that changes between Gray codes k-1 and k; variable 1 + bit.
      int bit = 0;
      while (!((k >> bit) & 1ull))
      {
        ++bit;
      }
      const int i = 1 + bit;
      energy += -2.0 * g[i] * this->Field(i, g);
      g[i] = -g[i];
      if (energy < bestEnergy - 1e-12)
      {
        bestEnergy = energy;
        best = g;
      }
    }
    return best;
  }
};
}

double FlowEnergy(
  const RegionGraph& graph, const FlowAdjustOptions& options, const std::vector<int>& signs)
{
  double e = 0.0;
  for (const RegionGraph::Edge& edge : graph.Edges)
  {
    const double c = signs[edge.A] * signs[edge.B] * Cosine(graph, edge.A, edge.B);
    e += Weight(graph, options, edge) * std::acos(c);
  }
  return e;
}

FlowAdjustResult ChooseRegionSigns(const RegionGraph& graph, const FlowAdjustOptions& options)
{
  const int n = static_cast<int>(graph.Area.size());
  FlowAdjustResult result;
  result.Signs.assign(n, 1);
  result.InitialEnergy = FlowEnergy(graph, options, result.Signs);
  result.FinalEnergy = result.InitialEnergy;
  if (n == 0)
  {
    return result;
  }

  // Collapse light edges: their regions keep their relative orientation.
  double heaviest = 0.0;
  for (const RegionGraph::Edge& e : graph.Edges)
  {
    heaviest = std::max(heaviest, Weight(graph, options, e));
  }
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (const RegionGraph::Edge& e : graph.Edges)
  {
    if (Weight(graph, options, e) < options.CollapseThreshold * heaviest)
    {
      parent[Find(parent, e.A)] = Find(parent, e.B);
    }
  }
  std::vector<int> group(n, -1);
  std::vector<int> roots;
  for (int a = 0; a < n; ++a)
  {
    const int r = Find(parent, a);
    if (group[r] < 0)
    {
      group[r] = static_cast<int>(roots.size());
      roots.push_back(r);
    }
    group[a] = group[r];
  }
  Ising ising;
  ising.N = static_cast<int>(roots.size());
  ising.Neighbours.resize(ising.N);
  {
    std::vector<std::pair<std::pair<int, int>, double>> couplings;
    for (const RegionGraph::Edge& e : graph.Edges)
    {
      const int gi = group[e.A], gj = group[e.B];
      if (gi == gj)
      {
        continue;
      }
      couplings.push_back({ { std::min(gi, gj), std::max(gi, gj) },
        Weight(graph, options, e) * std::asin(Cosine(graph, e.A, e.B)) });
    }
    std::sort(couplings.begin(), couplings.end());
    for (size_t k = 0; k < couplings.size();)
    {
      size_t m = k;
      double j = 0.0;
      while (m < couplings.size() && couplings[m].first == couplings[k].first)
      {
        j += couplings[m++].second;
      }
      const int a = couplings[k].first.first, b = couplings[k].first.second;
      ising.Neighbours[a].push_back({ b, j });
      ising.Neighbours[b].push_back({ a, j });
      k = m;
    }
  }
  result.Groups = ising.N;

  std::vector<int> g;
  if (ising.N <= options.ExactLimit)
  {
    g = ising.Exact();
    result.Exact = true;
  }
  else
  {
    // From keeping every sign, and from alternating signs along a BFS, which
    // is right wherever the flows are parallel.
    std::vector<int> keep(ising.N, 1);
    ising.LocalSearch(keep);
    std::vector<int> alternate(ising.N, 0);
    for (int seed = 0; seed < ising.N; ++seed)
    {
      if (alternate[seed] != 0)
      {
        continue;
      }
      alternate[seed] = 1;
      std::vector<int> queue = { seed };
      for (size_t q = 0; q < queue.size(); ++q)
      {
        for (const auto& nb : ising.Neighbours[queue[q]])
        {
          if (alternate[nb.first] == 0)
          {
            // Opposite where the coupling wants it (J > 0), same otherwise.
            alternate[nb.first] = nb.second > 0.0 ? -alternate[queue[q]] : alternate[queue[q]];
            queue.push_back(nb.first);
          }
        }
      }
    }
    ising.LocalSearch(alternate);
    g = ising.Energy(alternate) < ising.Energy(keep) ? alternate : keep;
  }
  for (int a = 0; a < n; ++a)
  {
    result.Signs[a] = g[group[a]];
  }
  result.FinalEnergy = FlowEnergy(graph, options, result.Signs);
  if (result.FinalEnergy < result.InitialEnergy)
  {
    // Cannot happen for the exact search; local search starts from keep.
    result.Signs.assign(n, 1);
    result.FinalEnergy = result.InitialEnergy;
  }
  return result;
}

} // namespace rap
