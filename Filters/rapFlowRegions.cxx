#include "rapFlowRegions.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>
#include <unordered_map>

namespace rap
{

namespace
{
constexpr double kTwoPi = 6.28318530717958647692;

int Mod(int a, int n)
{
  return ((a % n) + n) % n;
}

struct UnionFind
{
  std::vector<int> Parent;
  explicit UnionFind(int n)
    : Parent(n)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
  }
  int Find(int a)
  {
    while (this->Parent[a] != a)
    {
      a = this->Parent[a] = this->Parent[this->Parent[a]];
    }
    return a;
  }
  // Joins the sets of a and b; the smaller root stays the root.
  int Join(int a, int b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a != b)
    {
      this->Parent[std::max(a, b)] = std::min(a, b);
    }
    return std::min(a, b);
  }
};

// v turned by k 2 pi / n about the unit normal.
Vec3 Turned(const Vec3& v, const Vec3& normal, int k, int n)
{
  const double a = k * kTwoPi / n;
  return std::cos(a) * v + std::sin(a) * normal.cross(v);
}

double EdgeLength(const SurfaceMesh& mesh, int h)
{
  return (mesh.Point(mesh.To(h)) - mesh.Point(mesh.From(h))).norm();
}

// Multi-source Dijkstra on the mesh edges. cost(e) >= 0; sources start at 0.
struct EdgeDijkstra
{
  std::vector<double> Distance;
  std::vector<int> Source;
  std::vector<int> ParentEdge;

  template <class Cost>
  void Run(const SurfaceMesh& mesh, const std::vector<int>& sources,
    const std::vector<int>& sourceIds, const Cost& cost, double limit = HUGE_VAL)
  {
    const int nv = mesh.NumberOfVertices();
    this->Distance.assign(nv, HUGE_VAL);
    this->Source.assign(nv, -1);
    this->ParentEdge.assign(nv, -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    for (size_t k = 0; k < sources.size(); ++k)
    {
      this->Distance[sources[k]] = 0.0;
      this->Source[sources[k]] = sourceIds.empty() ? sources[k] : sourceIds[k];
      heap.emplace(0.0, sources[k]);
    }
    while (!heap.empty())
    {
      const Item top = heap.top();
      heap.pop();
      const int i = top.second;
      if (top.first > this->Distance[i])
      {
        continue;
      }
      for (int k = 0; k < mesh.NumberOfSpokes(i); ++k)
      {
        const int j = mesh.Spoke(i, k);
        int h = mesh.FindHalfEdge(i, j);
        h = h >= 0 ? h : mesh.FindHalfEdge(j, i);
        const int e = mesh.EdgeOf(h);
        const double d = top.first + cost(e);
        if (d < this->Distance[j] && d <= limit)
        {
          this->Distance[j] = d;
          this->Source[j] = this->Source[i];
          this->ParentEdge[j] = e;
          heap.emplace(d, j);
        }
      }
    }
  }
};
}

Vec3 FlowRegions::Motion(const SurfaceMesh& mesh, int f) const
{
  return Turned(this->Directions[f], mesh.FaceNormal(f), this->Turns[f], this->N);
}

int FlowRegions::Jump(const SurfaceMesh& mesh, int h) const
{
  if (this->Wanted[h] < 0)
  {
    return 0;
  }
  const int f = SurfaceMesh::FaceOf(h), g = SurfaceMesh::FaceOf(mesh.Twin(h));
  return Mod(this->Turns[g] - this->Turns[f] - this->Wanted[h], this->N);
}

int FlowRegions::MotionTurn(const SurfaceMesh& mesh, int h) const
{
  return this->Wanted[h] < 0 ? 0 : Mod(this->CurveTurn[h] + this->Jump(mesh, h), this->N);
}

bool FlowRegions::Compute(const SurfaceMesh& mesh, const std::vector<Vec3>& faceDirections,
  const std::vector<char>& holes, const std::vector<Vec3>& field,
  const std::vector<signed char>& curveEdges, const Options& options, std::string& error)
{
  const int nf = mesh.NumberOfFaces();
  if (options.Symmetry != 1 && options.Symmetry != 2 && options.Symmetry != 4)
  {
    error = "symmetry must be 1, 2 or 4, not " + std::to_string(options.Symmetry);
    return false;
  }
  if (static_cast<int>(faceDirections.size()) != nf ||
    (!holes.empty() && static_cast<int>(holes.size()) != nf))
  {
    error = "face directions and hole flags must be one per face";
    return false;
  }
  if (!field.empty() && static_cast<int>(field.size()) != mesh.NumberOfVertices())
  {
    error = "the field must have one direction per vertex";
    return false;
  }
  if (!curveEdges.empty() && static_cast<int>(curveEdges.size()) != mesh.NumberOfEdges())
  {
    error = "curve edge flags must be one per edge";
    return false;
  }
  this->N = options.Symmetry;
  const int turn = options.BoundaryTurn < 0 ? this->N / 2 : Mod(options.BoundaryTurn, this->N);
  this->Directions.assign(faceDirections.begin(), faceDirections.end());
  this->Holes.assign(nf, 0);
  for (int f = 0; f < nf && !holes.empty(); ++f)
  {
    this->Holes[f] = holes[f] != 0;
  }
  this->MakeLinks(mesh, curveEdges, turn);
  this->ChooseCuts(mesh, field, curveEdges, options);
  this->Propagate(mesh);
  this->FindRegions(mesh);
  this->MergedCount = 0;
  for (int pass = 0; pass < 20 && this->MergeSmallRegions(mesh, options); ++pass)
  {
    this->FindRegions(mesh);
  }
  this->Summarise(mesh);
  return true;
}

void FlowRegions::MakeLinks(
  const SurfaceMesh& mesh, const std::vector<signed char>& curveEdges, int turn)
{
  // Link h = (f -> g) wants g's motion = f's motion turned by the curve's
  // turn b (0 off curves). With g's direction a_g = (a_f carried across the
  // edge) turned by m, g's own turn must be f's plus b - m.
  const int ne = mesh.NumberOfEdges();
  this->Wanted.assign(3 * static_cast<size_t>(mesh.NumberOfFaces()), -1);
  this->CurveTurn.assign(this->Wanted.size(), 0);
  this->OnCurve.assign(ne, 0);
  for (int e = 0; e < ne; ++e)
  {
    const int h = mesh.EdgeHalfEdgeOf(e);
    const int t = mesh.Twin(h);
    const int f = SurfaceMesh::FaceOf(h);
    this->OnCurve[e] = !curveEdges.empty() && curveEdges[e] != 0;
    if (t < 0 || this->Holes[f] || this->Holes[SurfaceMesh::FaceOf(t)])
    {
      continue;
    }
    const int g = SurfaceMesh::FaceOf(t);
    // Carry a_f over the hinge: the same angle to the edge in g's plane.
    const Vec3 edge = (mesh.Point(mesh.To(h)) - mesh.Point(mesh.From(h))).normalized();
    const Vec3& a = this->Directions[f];
    const Vec3 carried = a.dot(edge) * edge +
      a.dot(mesh.FaceNormal(f).cross(edge)) * mesh.FaceNormal(g).cross(edge);
    int m = 0;
    double best = -HUGE_VAL;
    for (int k = 0; k < this->N; ++k)
    {
      const double d = Turned(carried, mesh.FaceNormal(g), k, this->N).dot(this->Directions[g]);
      if (d > best)
      {
        best = d;
        m = k;
      }
    }
    // The curve's left side is FaceOf(h) when the curve runs along h.
    const int b = curveEdges.empty() ? 0 : Mod(curveEdges[e] * turn, this->N);
    this->CurveTurn[h] = static_cast<signed char>(b);
    this->CurveTurn[t] = static_cast<signed char>(Mod(-b, this->N));
    this->Wanted[h] = static_cast<signed char>(Mod(b - m, this->N));
    this->Wanted[t] = static_cast<signed char>(Mod(m - b, this->N));
  }
}

void FlowRegions::ChooseCuts(const SurfaceMesh& mesh, const std::vector<Vec3>& field,
  const std::vector<signed char>& curveEdges, const Options& options)
{
  const int nv = mesh.NumberOfVertices();
  const int ne = mesh.NumberOfEdges();
  this->Deferred.assign(ne, 0);
  this->Continues.assign(ne, 0);
  this->TerminalCount = 0;
  if (this->N == 1)
  {
    return;
  }
  // Super-nodes: the vertices of each connected set of holes together, and
  // the boundary (node nv, the free terminal).
  UnionFind nodes(nv + 1);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    if (this->Holes[f])
    {
      const Triangle& t = mesh.Face(f);
      nodes.Join(t[0], t[1]);
      nodes.Join(t[0], t[2]);
    }
  }
  for (int v = 0; v < nv; ++v)
  {
    if (mesh.IsUsedVertex(v) && mesh.IsBoundaryVertex(v))
    {
      nodes.Join(v, nv);
    }
  }
  // Holonomy of each super-node: the wanted turns summed counter-clockwise
  // around its vertices (links inside a super-node cancel). Going round
  // From(h) counter-clockwise crosses h from its twin's face to its own.
  std::vector<int> holonomy(nv + 1, 0);
  std::vector<int> curveDegree(nv, 0);
  for (int h = 0; h < 3 * mesh.NumberOfFaces(); ++h)
  {
    const int t = mesh.Twin(h);
    if (t >= 0 && this->Wanted[t] >= 0)
    {
      holonomy[mesh.From(h)] += this->Wanted[t];
    }
  }
  for (int e = 0; e < ne && !curveEdges.empty(); ++e)
  {
    if (curveEdges[e])
    {
      const int h = mesh.EdgeHalfEdgeOf(e);
      ++curveDegree[mesh.From(h)];
      ++curveDegree[mesh.To(h)];
    }
  }
  std::vector<int> nodeHolonomy(nv + 1, 0);
  std::vector<char> curveEnd(nv + 1, 0);
  for (int v = 0; v < nv; ++v)
  {
    if (mesh.IsUsedVertex(v))
    {
      const int r = nodes.Find(v);
      nodeHolonomy[r] += holonomy[v];
      curveEnd[r] = curveEnd[r] || (curveDegree[v] % 2 == 1);
    }
  }
  const int sink = nodes.Find(nv);
  std::vector<int> super(nv + 1);
  for (int v = 0; v <= nv; ++v)
  {
    super[v] = nodes.Find(v);
  }
  std::vector<int> sources, sourceIds;
  std::vector<char> terminal(nv + 1, 0);
  for (int v = 0; v < nv; ++v)
  {
    if (!mesh.IsUsedVertex(v))
    {
      continue;
    }
    const int r = nodes.Find(v);
    if (r == v && r != sink && Mod(nodeHolonomy[r], this->N) != 0)
    {
      terminal[r] = 1;
      ++this->TerminalCount;
    }
  }
  if (this->TerminalCount == 0)
  {
    return;
  }
  for (int v = 0; v < nv; ++v)
  {
    const int r = mesh.IsUsedVertex(v) ? nodes.Find(v) : -1;
    if (r >= 0 && (terminal[r] || r == sink))
    {
      sources.push_back(v);
      sourceIds.push_back(r);
    }
  }

  // Distance to the curves, for the clearance cost.
  std::vector<double> clearance;
  if (options.CurveClearance > 0.0 && options.NearCurveCost > 0.0 && !curveEdges.empty())
  {
    std::vector<int> onCurve;
    for (int v = 0; v < nv; ++v)
    {
      if (curveDegree[v] > 0)
      {
        onCurve.push_back(v);
      }
    }
    EdgeDijkstra near;
    near.Run(
      mesh, onCurve, {},
      [&](int e) { return EdgeLength(mesh, mesh.EdgeHalfEdgeOf(e)); }, options.CurveClearance);
    clearance = std::move(near.Distance);
  }
  auto misalignment = [&](int h) {
    if (field.empty())
    {
      return 1.0;
    }
    const Vec3 t = mesh.Point(mesh.To(h)) - mesh.Point(mesh.From(h));
    double sum = 0.0;
    for (int v : { mesh.From(h), mesh.To(h) })
    {
      const Vec3& n = mesh.VertexNormal(v);
      const Vec3 tangent = t - t.dot(n) * n;
      const double len = tangent.norm();
      const double c = len > 0.0 ? tangent.dot(field[v]) / len : 0.0;
      const double s2 = std::max(0.0, 1.0 - c * c);
      // sin^2 of the angle to a line, of twice the angle to a cross's arms.
      sum += this->N == 4 ? 4.0 * s2 * (1.0 - s2) : s2;
    }
    return 0.5 * sum;
  };
  auto cost = [&](int e) {
    const int h = mesh.EdgeHalfEdgeOf(e);
    const int i = mesh.From(h), j = mesh.To(h);
    if (super[i] == super[j])
    {
      return 0.0;
    }
    const double length = EdgeLength(mesh, h);
    if (!curveEdges.empty() && curveEdges[e])
    {
      return length * options.CurveWeight;
    }
    double factor = options.AlignedCost + (1.0 - options.AlignedCost) * misalignment(h);
    if (!clearance.empty())
    {
      const double d = std::min(clearance[i], clearance[j]);
      factor *= 1.0 + options.NearCurveCost * std::max(0.0, 1.0 - d / options.CurveClearance);
    }
    return length * factor;
  };
  EdgeDijkstra cells;
  cells.Run(mesh, sources, sourceIds, cost);

  // Mehlhorn: bridges between the terminals' cells, cheapest first, merging
  // while either side's holonomy is not yet zero (and it has no boundary).
  struct Bridge
  {
    double Cost;
    int Edge;
    bool operator<(const Bridge& o) const
    {
      return this->Cost < o.Cost || (this->Cost == o.Cost && this->Edge < o.Edge);
    }
  };
  std::vector<Bridge> bridges;
  for (int e = 0; e < ne; ++e)
  {
    const int h = mesh.EdgeHalfEdgeOf(e);
    const int a = cells.Source[mesh.From(h)], b = cells.Source[mesh.To(h)];
    if (a >= 0 && b >= 0 && a != b)
    {
      bridges.push_back(
        { cells.Distance[mesh.From(h)] + cost(e) + cells.Distance[mesh.To(h)], e });
    }
  }
  std::sort(bridges.begin(), bridges.end());
  UnionFind components(nv + 1);
  std::vector<int> sum(nodeHolonomy);
  std::vector<char> free(nv + 1, 0), holdsEnd(curveEnd);
  free[sink] = 1;
  auto active = [&](int r) { return !free[r] && Mod(sum[r], this->N) != 0; };
  std::vector<int> chosen;
  for (const Bridge& bridge : bridges)
  {
    const int h = mesh.EdgeHalfEdgeOf(bridge.Edge);
    const int a = components.Find(cells.Source[mesh.From(h)]);
    const int b = components.Find(cells.Source[mesh.To(h)]);
    if (a == b || !(active(a) || active(b)))
    {
      continue;
    }
    const int r = components.Join(a, b);
    sum[r] = sum[a] + sum[b];
    free[r] = free[a] || free[b];
    holdsEnd[r] = holdsEnd[a] || holdsEnd[b];
    chosen.push_back(bridge.Edge);
  }
  // The chosen bridges and the shortest paths behind them are crossed last.
  for (int e : chosen)
  {
    const int h = mesh.EdgeHalfEdgeOf(e);
    const char kind = holdsEnd[components.Find(cells.Source[mesh.From(h)])];
    std::vector<int> path = { e };
    for (int v : { mesh.From(h), mesh.To(h) })
    {
      for (int p = cells.ParentEdge[v]; p >= 0;)
      {
        path.push_back(p);
        const int ph = mesh.EdgeHalfEdgeOf(p);
        v = mesh.From(ph) == v ? mesh.To(ph) : mesh.From(ph);
        p = cells.ParentEdge[v];
      }
    }
    for (int p : path)
    {
      this->Deferred[p] = 1;
      this->Continues[p] = static_cast<char>(this->Continues[p] || kind);
    }
  }
}

void FlowRegions::Propagate(const SurfaceMesh& mesh)
{
  // Breadth first over the links, crossing the chosen cuts only when nothing
  // else is left: off the cuts every closed path then has trivial holonomy.
  const int nf = mesh.NumberOfFaces();
  this->Turns.assign(nf, 0);
  std::vector<char> seen(nf, 0);
  std::vector<int> queue;
  queue.reserve(nf);
  std::vector<int> deferred;
  for (int seed = 0; seed < nf; ++seed)
  {
    if (seen[seed] || this->Holes[seed])
    {
      continue;
    }
    seen[seed] = 1;
    queue.assign(1, seed);
    size_t head = 0, next = 0;
    deferred.clear();
    while (true)
    {
      while (head < queue.size())
      {
        const int f = queue[head++];
        for (int k = 0; k < 3; ++k)
        {
          const int h = 3 * f + k;
          if (this->Wanted[h] < 0)
          {
            continue;
          }
          const int g = SurfaceMesh::FaceOf(mesh.Twin(h));
          if (seen[g])
          {
            continue;
          }
          if (this->Deferred[mesh.EdgeOf(h)])
          {
            deferred.push_back(h);
            continue;
          }
          this->Turns[g] = Mod(this->Turns[f] + this->Wanted[h], this->N);
          seen[g] = 1;
          queue.push_back(g);
        }
      }
      while (next < deferred.size() && seen[SurfaceMesh::FaceOf(mesh.Twin(deferred[next]))])
      {
        ++next;
      }
      if (next == deferred.size())
      {
        break;
      }
      const int h = deferred[next];
      const int g = SurfaceMesh::FaceOf(mesh.Twin(h));
      this->Turns[g] = Mod(this->Turns[SurfaceMesh::FaceOf(h)] + this->Wanted[h], this->N);
      seen[g] = 1;
      queue.push_back(g);
    }
  }
  // Holes take a neighbour's turn (they show no pattern; this keeps per-point
  // outputs next to them continuous).
  for (int pass = 0; pass < 3; ++pass)
  {
    for (int f = 0; f < nf; ++f)
    {
      for (int k = 0; k < 3 && !seen[f]; ++k)
      {
        const int t = mesh.Twin(3 * f + k);
        if (t >= 0 && seen[SurfaceMesh::FaceOf(t)] == 1)
        {
          this->Turns[f] = this->Turns[SurfaceMesh::FaceOf(t)];
          seen[f] = 2;
        }
      }
    }
    for (char& s : seen)
    {
      s = s ? 1 : 0;
    }
  }
}

void FlowRegions::FindRegions(const SurfaceMesh& mesh)
{
  const int nf = mesh.NumberOfFaces();
  UnionFind regions(nf);
  for (int h = 0; h < 3 * nf; ++h)
  {
    if (this->Wanted[h] >= 0 && mesh.Twin(h) > h && this->MotionTurn(mesh, h) == 0)
    {
      regions.Join(SurfaceMesh::FaceOf(h), SurfaceMesh::FaceOf(mesh.Twin(h)));
    }
  }
  // Patterned faces are numbered in order of their first face; then each hole
  // joins the region of a neighbour (never two: a hole on a curve must not
  // join the two sides), and holes touching no region get their own.
  this->Regions.assign(nf, -1);
  this->RegionCount = 0;
  std::vector<int> id(nf, -1);
  for (int f = 0; f < nf; ++f)
  {
    if (!this->Holes[f])
    {
      const int r = regions.Find(f);
      id[r] = id[r] < 0 ? this->RegionCount++ : id[r];
      this->Regions[f] = id[r];
    }
  }
  for (bool changed = true; changed;)
  {
    changed = false;
    for (int f = 0; f < nf; ++f)
    {
      for (int k = 0; k < 3 && this->Regions[f] < 0; ++k)
      {
        const int t = mesh.Twin(3 * f + k);
        if (t >= 0 && this->Regions[SurfaceMesh::FaceOf(t)] >= 0)
        {
          this->Regions[f] = this->Regions[SurfaceMesh::FaceOf(t)];
          changed = true;
        }
      }
    }
  }
  for (int f = 0; f < nf; ++f)
  {
    if (this->Regions[f] < 0)
    {
      this->Regions[f] = this->RegionCount++;
    }
  }
}

bool FlowRegions::MergeSmallRegions(const SurfaceMesh& mesh, const Options& options)
{
  if (this->N == 1 || (options.MinimumRegionArea <= 0.0 && options.MinimumRegionWidth <= 0.0))
  {
    return false;
  }
  const int nf = mesh.NumberOfFaces();
  std::vector<double> area(this->RegionCount, 0.0), perimeter(this->RegionCount, 0.0);
  for (int f = 0; f < nf; ++f)
  {
    const int r = this->Regions[f];
    area[r] += mesh.FaceArea(f);
    for (int k = 0; k < 3; ++k)
    {
      const int t = mesh.Twin(3 * f + k);
      if (t < 0 || this->Regions[SurfaceMesh::FaceOf(t)] != r)
      {
        perimeter[r] += EdgeLength(mesh, 3 * f + k);
      }
    }
  }
  auto small = [&](int r) {
    return area[r] < options.MinimumRegionArea ||
      (perimeter[r] > 0.0 && 2.0 * area[r] / perimeter[r] < options.MinimumRegionWidth);
  };
  std::vector<int> order;
  for (int r = 0; r < this->RegionCount; ++r)
  {
    if (small(r))
    {
      order.push_back(r);
    }
  }
  if (order.empty())
  {
    return false;
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) { return area[a] < area[b]; });
  std::vector<std::vector<int>> faces(this->RegionCount);
  for (int f = 0; f < nf; ++f)
  {
    if (small(this->Regions[f]))
    {
      faces[this->Regions[f]].push_back(f);
    }
  }
  // Each pass joins a small region to its neighbour with the longest shared
  // boundary, by the turn that makes the motion continuous across most of it.
  std::vector<char> touched(this->RegionCount, 0);
  bool merged = false;
  for (int s : order)
  {
    if (touched[s])
    {
      continue;
    }
    std::unordered_map<long long, double> shared; // (neighbour, turn) -> length
    for (int f : faces[s])
    {
      for (int k = 0; k < 3; ++k)
      {
        const int h = 3 * f + k;
        const int t = mesh.Twin(h);
        if (t < 0 || this->Wanted[t] < 0)
        {
          continue;
        }
        const int n = this->Regions[SurfaceMesh::FaceOf(t)];
        if (n != s)
        {
          shared[static_cast<long long>(n) * this->N + this->MotionTurn(mesh, t)] +=
            EdgeLength(mesh, h);
        }
      }
    }
    long long best = -1;
    double bestLength = 0.0;
    for (const auto& kv : shared)
    {
      if (kv.second > bestLength || (kv.second == bestLength && kv.first < best))
      {
        best = kv.first;
        bestLength = kv.second;
      }
    }
    if (best < 0 || touched[best / this->N])
    {
      continue;
    }
    const int delta = static_cast<int>(best % this->N);
    for (int f : faces[s])
    {
      this->Turns[f] = Mod(this->Turns[f] - delta, this->N);
    }
    touched[s] = touched[best / this->N] = 1;
    ++this->MergedCount;
    merged = true;
  }
  return merged;
}

void FlowRegions::Summarise(const SurfaceMesh& mesh)
{
  this->Cuts.clear();
  this->CutTurnValues.clear();
  this->CutKinds.clear();
  this->CutTotal = 0.0;
  double curveLength = 0.0, kept = 0.0;
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const int h = mesh.EdgeHalfEdgeOf(e);
    if (this->Wanted[h] < 0)
    {
      continue;
    }
    const double length = EdgeLength(mesh, h);
    if (this->OnCurve[e])
    {
      curveLength += length;
      kept += this->Jump(mesh, h) == 0 ? length : 0.0;
    }
    else if (const int turn = this->MotionTurn(mesh, h))
    {
      this->Cuts.push_back(e);
      this->CutTurnValues.push_back(turn);
      this->CutKinds.push_back(this->Continues[e]);
      this->CutTotal += length;
    }
  }
  this->Agreement = curveLength > 0.0 ? kept / curveLength : 1.0;
}

} // namespace rap
