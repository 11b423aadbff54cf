#include "rapFlowAdjust.h"

#include "rapUnionFind.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace rap
{

namespace
{
double EdgeEnergy(const RegionGraph& g, const FlowAdjustOptions& o, const RegionGraph::Edge& e,
  int ta, int tb)
{
  const int k = ta * g.Turns + tb;
  const double w = o.Alpha * e.Parallel[k] + o.Beta * (g.Area[e.A] + g.Area[e.B]);
  const double c = e.Length > 0.0 ? e.Cosine[k] / e.Length : 0.0;
  return w * std::acos(std::min(1.0, std::max(-1.0, c)));
}


// The groups' problem: per group a unary table, per pair of groups a table
// of the energy for each pair of turns. Maximise the sum.
struct Problem
{
  int L = 2;
  int G = 0;
  std::vector<std::vector<double>> Unary;
  struct Neighbour
  {
    int Other;
    // Table indexed (own turn) * L + (other's turn).
    std::vector<double> Table;
  };
  std::vector<std::vector<Neighbour>> Neighbours;

  void Fill(
    const RegionGraph& graph, const FlowAdjustOptions& options, const std::vector<int>& group);

  double Local(int g, int t, const std::vector<int>& turns) const
  {
    double e = this->Unary[g][t];
    for (const Neighbour& nb : this->Neighbours[g])
    {
      e += nb.Table[t * this->L + turns[nb.Other]];
    }
    return e;
  }
  double Energy(const std::vector<int>& turns) const
  {
    double e = 0.0;
    for (int g = 0; g < this->G; ++g)
    {
      e += this->Unary[g][turns[g]];
      for (const Neighbour& nb : this->Neighbours[g])
      {
        e += nb.Other > g ? nb.Table[turns[g] * this->L + turns[nb.Other]] : 0.0;
      }
    }
    return e;
  }
  void LocalSearch(std::vector<int>& turns) const
  {
    for (int sweep = 0; sweep < 100; ++sweep)
    {
      bool changed = false;
      for (int g = 0; g < this->G; ++g)
      {
        int best = turns[g];
        double bestEnergy = this->Local(g, best, turns);
        for (int t = 0; t < this->L; ++t)
        {
          const double e = this->Local(g, t, turns);
          if (e > bestEnergy + 1e-12)
          {
            best = t;
            bestEnergy = e;
          }
        }
        changed = changed || best != turns[g];
        turns[g] = best;
      }
      if (!changed)
      {
        return;
      }
    }
  }
  // Every assignment, depth first, adding each group's terms with the groups
  // before it.
  std::vector<int> Exact() const
  {
    std::vector<int> turns(this->G, 0), best(this->G, 0);
    double bestEnergy = -HUGE_VAL;
    std::vector<double> partial(this->G + 1, 0.0);
    int g = 0;
    std::vector<int> next(this->G, 0);
    while (g >= 0)
    {
      if (g == this->G)
      {
        if (partial[g] > bestEnergy + 1e-12)
        {
          bestEnergy = partial[g];
          best = turns;
        }
        --g;
        continue;
      }
      if (next[g] == this->L)
      {
        next[g] = 0;
        --g;
        continue;
      }
      const int t = next[g]++;
      turns[g] = t;
      double e = this->Unary[g][t];
      for (const Neighbour& nb : this->Neighbours[g])
      {
        e += nb.Other < g ? nb.Table[t * this->L + turns[nb.Other]] : 0.0;
      }
      partial[g + 1] = partial[g] + e;
      ++g;
    }
    return best;
  }
  // Breadth first from group 0: each group takes the turn best with its
  // neighbours assigned so far.
  std::vector<int> Greedy() const
  {
    std::vector<int> turns(this->G, 0);
    std::vector<char> done(this->G, 0);
    for (int seed = 0; seed < this->G; ++seed)
    {
      if (done[seed])
      {
        continue;
      }
      done[seed] = 1;
      std::vector<int> queue = { seed };
      for (size_t q = 0; q < queue.size(); ++q)
      {
        for (const Neighbour& nb : this->Neighbours[queue[q]])
        {
          if (done[nb.Other])
          {
            continue;
          }
          int best = 0;
          double bestEnergy = -HUGE_VAL;
          for (int t = 0; t < this->L; ++t)
          {
            double e = this->Unary[nb.Other][t];
            for (const Neighbour& m : this->Neighbours[nb.Other])
            {
              e += done[m.Other] ? m.Table[t * this->L + turns[m.Other]] : 0.0;
            }
            if (e > bestEnergy)
            {
              best = t;
              bestEnergy = e;
            }
          }
          turns[nb.Other] = best;
          done[nb.Other] = 1;
          queue.push_back(nb.Other);
        }
      }
    }
    return turns;
  }
};

// Groups of regions joined by light edges.
std::vector<int> Collapse(
  const RegionGraph& graph, const FlowAdjustOptions& options, int& groupCount)
{
  const int n = static_cast<int>(graph.Area.size());
  auto weight = [&](const RegionGraph::Edge& e) {
    return options.Alpha * e.Parallel[0] + options.Beta * (graph.Area[e.A] + graph.Area[e.B]);
  };
  double heaviest = 0.0;
  for (const RegionGraph::Edge& e : graph.Edges)
  {
    heaviest = std::max(heaviest, weight(e));
  }
  UnionFind sets(n);
  for (const RegionGraph::Edge& e : graph.Edges)
  {
    if (weight(e) < options.CollapseThreshold * heaviest)
    {
      sets.Join(e.A, e.B);
    }
  }
  std::vector<int> group(n, -1), id(n, -1);
  groupCount = 0;
  for (int a = 0; a < n; ++a)
  {
    const int r = sets.Find(a);
    id[r] = id[r] < 0 ? groupCount++ : id[r];
    group[a] = id[r];
  }
  return group;
}

// Problem::Fill: per group its energy with each turn (the edges inside it)
// and per neighbouring group the energy table of each pair of turns (the
// edges between them), from the region graph and the regions' groups.
void Problem::Fill(
  const RegionGraph& graph, const FlowAdjustOptions& options, const std::vector<int>& group)
{
  const int L = this->L;
  this->Unary.assign(this->G, std::vector<double>(L, 0.0));
  this->Neighbours.resize(this->G);
  std::map<std::pair<int, int>, std::vector<double>> tables;
  for (const RegionGraph::Edge& e : graph.Edges)
  {
    const int ga = group[e.A], gb = group[e.B];
    if (ga == gb)
    {
      for (int t = 0; t < L; ++t)
      {
        this->Unary[ga][t] += EdgeEnergy(graph, options, e, t, t);
      }
      continue;
    }
    // Stored once per pair, indexed by the lower group's turn first.
    const bool swap = ga > gb;
    std::vector<double>& table = tables[{ std::min(ga, gb), std::max(ga, gb) }];
    table.resize(static_cast<size_t>(L) * L, 0.0);
    for (int ta = 0; ta < L; ++ta)
    {
      for (int tb = 0; tb < L; ++tb)
      {
        table[swap ? tb * L + ta : ta * L + tb] += EdgeEnergy(graph, options, e, ta, tb);
      }
    }
  }
  for (const auto& kv : tables)
  {
    const int a = kv.first.first, b = kv.first.second;
    std::vector<double> transposed(kv.second.size());
    for (int ta = 0; ta < L; ++ta)
    {
      for (int tb = 0; tb < L; ++tb)
      {
        transposed[tb * L + ta] = kv.second[ta * L + tb];
      }
    }
    this->Neighbours[a].push_back({ b, kv.second });
    this->Neighbours[b].push_back({ a, transposed });
  }
}
}

double FlowEnergy(
  const RegionGraph& graph, const FlowAdjustOptions& options, const std::vector<int>& turns)
{
  double e = 0.0;
  for (const RegionGraph::Edge& edge : graph.Edges)
  {
    e += EdgeEnergy(graph, options, edge, turns[edge.A], turns[edge.B]);
  }
  return e;
}

FlowAdjustResult ChooseRegionTurns(const RegionGraph& graph, const FlowAdjustOptions& options)
{
  const int n = static_cast<int>(graph.Area.size());
  const int L = std::max(1, graph.Turns);
  FlowAdjustResult result;
  result.Turns.assign(n, 0);
  result.InitialEnergy = result.FinalEnergy = FlowEnergy(graph, options, result.Turns);
  if (n == 0 || L == 1)
  {
    return result;
  }
  Problem problem;
  problem.L = L;
  const std::vector<int> group = Collapse(graph, options, problem.G);
  result.Groups = problem.G;
  problem.Fill(graph, options, group);

  std::vector<int> turns;
  if (std::pow(static_cast<double>(L), problem.G) <= options.ExactStates)
  {
    turns = problem.Exact();
    result.Exact = true;
  }
  else
  {
    std::vector<int> keep(problem.G, 0);
    problem.LocalSearch(keep);
    std::vector<int> greedy = problem.Greedy();
    problem.LocalSearch(greedy);
    turns = problem.Energy(greedy) > problem.Energy(keep) ? greedy : keep;
  }
  for (int a = 0; a < n; ++a)
  {
    result.Turns[a] = turns[group[a]];
  }
  result.FinalEnergy = FlowEnergy(graph, options, result.Turns);
  if (result.FinalEnergy < result.InitialEnergy)
  {
    // Collapsed groups or local search can do worse than no turns at all.
    result.Turns.assign(n, 0);
    result.FinalEnergy = result.InitialEnergy;
  }
  return result;
}

} // namespace rap
