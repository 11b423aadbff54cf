#include "rapFlowRegions.h"

#include "rapStreamline.h"
#include "rapUnionFind.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <queue>
#include <unordered_map>

namespace rap
{

namespace
{

double EdgeLength(const SurfaceMesh& mesh, int h)
{
  return (mesh.Point(mesh.To(h)) - mesh.Point(mesh.From(h))).norm();
}

}

// Per spoke k of every vertex v (in the mesh's spoke order): the edge to
// that neighbour and v's own index among the neighbour's spokes, found once
// from the fan faces so that the searches below need no FindHalfEdge (two
// scans of two one-rings) for every edge they relax.
struct SpokeTable
{
  std::vector<int> Start; // per vertex: its first spoke entry
  std::vector<int> Edges;
  std::vector<int> Back;

  explicit SpokeTable(const SurfaceMesh& mesh)
  {
    const int nv = mesh.NumberOfVertices();
    this->Start.resize(static_cast<size_t>(nv) + 1);
    this->Start[0] = 0;
    for (int v = 0; v < nv; ++v)
    {
      this->Start[v + 1] = this->Start[v] + mesh.NumberOfSpokes(v);
    }
    this->Edges.assign(this->Start.back(), -1);
    this->Back.assign(this->Start.back(), -1);
    for (int v = 0; v < nv; ++v)
    {
      const int spokes = mesh.NumberOfSpokes(v);
      for (int k = 0; k < spokes; ++k)
      {
        const int w = mesh.Spoke(v, k);
        // Spoke k lies on fan face k (between spokes k and k + 1) and on fan
        // face k - 1; a boundary vertex's last spoke only on the latter.
        int e = -1;
        for (int f : { mesh.SpokeFace(v, k), mesh.SpokeFace(v, (k + spokes - 1) % spokes) })
        {
          for (int c = 0; c < 3 && e < 0 && f >= 0; ++c)
          {
            const int h = 3 * f + c;
            const int a = mesh.From(h), b = mesh.To(h);
            e = (a == v && b == w) || (a == w && b == v) ? mesh.EdgeOf(h) : -1;
          }
          if (e >= 0)
          {
            break;
          }
        }
        if (e < 0)
        {
          // Not on a fan face (never for a valid one-ring): search as before.
          int h = mesh.FindHalfEdge(v, w);
          h = h >= 0 ? h : mesh.FindHalfEdge(w, v);
          e = mesh.EdgeOf(h);
        }
        this->Edges[this->Start[v] + k] = e;
        this->Back[this->Start[v] + k] = mesh.SpokeIndex(w, v);
      }
    }
  }
  /** The edge from v to its spoke k. */
  int Edge(int v, int k) const { return this->Edges[this->Start[v] + k]; }
  /** The index of v among the spokes of its spoke k. */
  int BackIndex(int v, int k) const { return this->Back[this->Start[v] + k]; }
};

// A min-heap of vertices keyed on (Distance[v], v), 4-ary, with its
// vertices' places so that a lower distance moves a vertex up instead of
// adding an entry (the search's heap holds each vertex once, not once per
// relaxation). Ties go to the lower vertex id: the order in which
// std::priority_queue on (distance, vertex) pairs pops its live entries, so
// a search gives the same distances, sources and parents with either.
struct VertexHeap
{
  std::vector<int> Items;
  std::vector<int> Place; // per vertex: its index in Items, -1 outside
  const double* Key = nullptr;

  void Reset(int vertices, const double* key)
  {
    this->Items.clear();
    this->Place.assign(vertices, -1);
    this->Key = key;
  }
  bool Empty() const { return this->Items.empty(); }
  bool Before(int a, int b) const
  {
    const double ka = this->Key[a], kb = this->Key[b];
    return ka < kb || (ka == kb && a < b);
  }
  /** Add v, or move it up after its key went down. */
  void Update(int v)
  {
    int at = this->Place[v];
    if (at < 0)
    {
      at = static_cast<int>(this->Items.size());
      this->Items.push_back(v);
    }
    while (at > 0)
    {
      const int parent = (at - 1) / 4;
      const int p = this->Items[parent];
      if (!this->Before(v, p))
      {
        break;
      }
      this->Items[at] = p;
      this->Place[p] = at;
      at = parent;
    }
    this->Items[at] = v;
    this->Place[v] = at;
  }
  int Pop()
  {
    const int top = this->Items.front();
    this->Place[top] = -1;
    const int last = this->Items.back();
    this->Items.pop_back();
    const int size = static_cast<int>(this->Items.size());
    if (size > 0)
    {
      int at = 0;
      for (;;)
      {
        const int first = 4 * at + 1;
        if (first >= size)
        {
          break;
        }
        int best = first;
        const int end = std::min(first + 4, size);
        for (int c = first + 1; c < end; ++c)
        {
          best = this->Before(this->Items[c], this->Items[best]) ? c : best;
        }
        if (!this->Before(this->Items[best], last))
        {
          break;
        }
        this->Items[at] = this->Items[best];
        this->Place[this->Items[at]] = at;
        at = best;
      }
      this->Items[at] = last;
      this->Place[last] = at;
    }
    return top;
  }
};

// Multi-source Dijkstra on the mesh edges. cost(e) >= 0; sources start at 0.
// A search run again reuses its tables (and its heap's).
struct EdgeDijkstra
{
  std::vector<double> Distance;
  std::vector<int> Source;
  std::vector<int> ParentEdge;
  VertexHeap Heap;

  template <class Cost>
  void Run(const SurfaceMesh& mesh, const SpokeTable& spokes, const std::vector<int>& sources,
    const std::vector<int>& sourceIds, const Cost& cost, double limit = HUGE_VAL)
  {
    const int nv = mesh.NumberOfVertices();
    this->Distance.assign(nv, HUGE_VAL);
    this->Source.assign(nv, -1);
    this->ParentEdge.assign(nv, -1);
    VertexHeap& heap = this->Heap;
    heap.Reset(nv, this->Distance.data());
    for (size_t k = 0; k < sources.size(); ++k)
    {
      this->Distance[sources[k]] = 0.0;
      this->Source[sources[k]] = sourceIds.empty() ? sources[k] : sourceIds[k];
      heap.Update(sources[k]);
    }
    this->Settle(mesh, spokes, cost, limit);
  }

  /**
   * The search again after the costs of the edges raised went up (never
   * down): only the vertices whose path crossed one of them are searched
   * again, from their neighbours outside that set. The others keep their
   * distance, source and parent edge, which no dearer edge can better; the
   * distances are those of a search from scratch (sources and parents may
   * differ between paths of exactly equal cost).
   */
  template <class Cost>
  void Raise(const SurfaceMesh& mesh, const SpokeTable& spokes, const std::vector<int>& raised,
    const Cost& cost)
  {
    const int nv = mesh.NumberOfVertices();
    std::vector<char> isRaised(static_cast<size_t>(mesh.NumberOfEdges()), 0);
    for (int e : raised)
    {
      isRaised[e] = 1;
    }
    // Per vertex: 1 where its path crosses a raised edge, 2 where not (0:
    // not known yet), found up the parent edges once per vertex.
    std::vector<char> state(nv, 0);
    std::vector<int> chain;
    for (int v = 0; v < nv; ++v)
    {
      int at = v;
      while (state[at] == 0)
      {
        const int e = this->ParentEdge[at];
        if (e < 0 || isRaised[e])
        {
          state[at] = e < 0 ? 2 : 1;
          break;
        }
        chain.push_back(at);
        const int h = mesh.EdgeHalfEdgeOf(e);
        at = mesh.From(h) == at ? mesh.To(h) : mesh.From(h);
      }
      for (int c : chain)
      {
        state[c] = state[at];
      }
      chain.clear();
    }
    VertexHeap& heap = this->Heap;
    heap.Reset(nv, this->Distance.data());
    for (int v = 0; v < nv; ++v)
    {
      if (state[v] == 1)
      {
        this->Distance[v] = HUGE_VAL;
        this->Source[v] = -1;
        this->ParentEdge[v] = -1;
      }
    }
    for (int v = 0; v < nv; ++v)
    {
      if (state[v] != 1)
      {
        continue;
      }
      const int first = spokes.Start[v];
      const int count = spokes.Start[v + 1] - first;
      for (int k = 0; k < count; ++k)
      {
        const int u = mesh.Spoke(v, k);
        const double d = this->Distance[u] + cost(spokes.Edges[first + k]);
        if (state[u] == 2 && d < this->Distance[v])
        {
          this->Distance[v] = d;
          this->Source[v] = this->Source[u];
          this->ParentEdge[v] = spokes.Edges[first + k];
        }
      }
      if (this->Distance[v] < HUGE_VAL)
      {
        heap.Update(v);
      }
    }
    this->Settle(mesh, spokes, cost, HUGE_VAL);
  }

private:
  // Dijkstra's loop over the heap as it is.
  template <class Cost>
  void Settle(const SurfaceMesh& mesh, const SpokeTable& spokes, const Cost& cost, double limit)
  {
    VertexHeap& heap = this->Heap;
    while (!heap.Empty())
    {
      const int i = heap.Pop();
      const double di = this->Distance[i];
      const int first = spokes.Start[i];
      const int count = spokes.Start[i + 1] - first;
      for (int k = 0; k < count; ++k)
      {
        const int j = mesh.Spoke(i, k);
        const double d = di + cost(spokes.Edges[first + k]);
        if (d < this->Distance[j] && d <= limit)
        {
          this->Distance[j] = d;
          this->Source[j] = this->Source[i];
          this->ParentEdge[j] = spokes.Edges[first + k];
          heap.Update(j);
        }
      }
    }
  }
};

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

namespace
{
// FlowRegions::Compute's inputs: a valid symmetry and one value per face,
// vertex or edge; false with the error otherwise.
bool CheckInputs(const SurfaceMesh& mesh, const std::vector<Vec3>& faceDirections,
  const std::vector<char>& holes, const std::vector<Vec3>& field,
  const std::vector<signed char>& curveEdges, const FlowRegions::Options& options,
  std::string& error)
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
  return true;
}
}

void FlowRegions::Plan(const SurfaceMesh& mesh, const Options& options)
{
  this->Propagate(mesh);
  this->FindRegions(mesh);
  this->MergedCount = 0;
  this->Pockets.assign(mesh.NumberOfEdges(), 0);
  // Parts: the regions before any join, then joined as the small ones join.
  this->Parts.assign(this->Regions.begin(), this->Regions.end());
  this->PartSets = std::vector<int>(this->RegionCount);
  std::iota(this->PartSets.begin(), this->PartSets.end(), 0);
  this->RegionArea.clear();
  this->RegionPerimeter.clear();
  for (int pass = 0; pass < 20 && this->MergeSmallRegions(mesh, options); ++pass)
  {
  }
  if (this->MergedCount > 0 && this->TurnRegions(mesh))
  {
    this->FindRegions(mesh);
  }
  const int joined = this->MergedCount;
  this->JoinTinyRegions(mesh, options);
  if (this->MergedCount > joined && this->TurnRegions(mesh))
  {
    // A sliver between two curves that joined one side took both curves'
    // turn; turning the other side gives one back. Each tiny region went
    // with the parts of the faces it continues, so the turns keep it with
    // them; any that they leave tiny joins once more.
    this->FindRegions(mesh);
    this->JoinTinyRegions(mesh, options);
  }
  this->Parts.clear();
  this->PartSets.clear();
  this->RegionArea.clear();
  this->RegionPerimeter.clear();
  this->Summarise(mesh);
  this->PlanAgreementValues.push_back(this->Agreement);
}

void FlowRegions::JoinTinyRegions(const SurfaceMesh& mesh, const Options& options)
{
  // After the turns of whole parts, which split small regions off again
  // where that gives curves their turn back: the tiny ones join for good
  // (no turns of parts after these joins).
  if (options.TinyRegionArea <= 0.0 && options.TinyRegionWidth <= 0.0)
  {
    return;
  }
  Options tiny = options;
  tiny.MinimumRegionArea = options.TinyRegionArea;
  tiny.MinimumRegionWidth = options.TinyRegionWidth;
  this->RegionArea.clear();
  this->RegionPerimeter.clear();
  for (int pass = 0; pass < 50 && this->MergeSmallRegions(mesh, tiny, true); ++pass)
  {
  }
}

int FlowRegions::PartOf(int f)
{
  int a = this->Parts[f];
  while (this->PartSets[a] != a)
  {
    a = this->PartSets[a] = this->PartSets[this->PartSets[a]];
  }
  return a;
}

// Long by design: the part-pair table of kept curve length and the local
// search that reads it are one small algorithm over the same maps.
bool FlowRegions::TurnRegions(const SurfaceMesh& mesh)
{
  // Joining a sliver between two curves makes the curves lose their turn on
  // both sides of the sliver; turning whole parts (the regions before the
  // joins, each joined one with its neighbour) gives it back where the part
  // graph allows. Per pair of parts (a < b) the curve length kept for each
  // turn of b relative to a; maximised by local search from no turns (each
  // part's best turn given its neighbours'), never worse.
  const int n = this->N;
  std::map<std::pair<int, int>, std::vector<double>> kept;
  for (int h = 0; h < 3 * mesh.NumberOfFaces(); ++h)
  {
    const int t = mesh.Twin(h);
    if (t < h || this->Wanted[h] < 0 || !this->OnCurve[mesh.EdgeOf(h)])
    {
      continue;
    }
    int a = this->PartOf(SurfaceMesh::FaceOf(h)), b = this->PartOf(SurfaceMesh::FaceOf(t));
    if (a == b)
    {
      continue;
    }
    // Turning b by k relative to a keeps the link if its jump becomes 0.
    int k = Mod(-this->Jump(mesh, h), n);
    if (a > b)
    {
      std::swap(a, b);
      k = Mod(-k, n);
    }
    std::vector<double>& w = kept[{ a, b }];
    w.resize(n, 0.0);
    w[k] += EdgeLength(mesh, h);
  }
  const int parts = static_cast<int>(this->PartSets.size());
  std::vector<std::vector<std::pair<int, const std::vector<double>*>>> neighbours(parts);
  for (const auto& kv : kept)
  {
    neighbours[kv.first.first].push_back({ kv.first.second, &kv.second });
    neighbours[kv.first.second].push_back({ -1 - kv.first.first, &kv.second });
  }
  std::vector<int> turn(parts, 0);
  auto local = [&](int r, int t) {
    double sum = 0.0;
    for (const auto& nb : neighbours[r])
    {
      // nb.first >= 0: r is the lower region; else r is the higher one.
      sum += nb.first >= 0 ? (*nb.second)[Mod(turn[nb.first] - t, n)]
                           : (*nb.second)[Mod(t - turn[-1 - nb.first], n)];
    }
    return sum;
  };
  bool changed = false;
  for (int sweep = 0; sweep < 50; ++sweep)
  {
    bool improved = false;
    for (int r = 0; r < parts; ++r)
    {
      const double now = local(r, turn[r]);
      for (int t = 0; t < n; ++t)
      {
        if (t != turn[r] && local(r, t) > now + 1e-12)
        {
          turn[r] = t;
          improved = changed = true;
          break;
        }
      }
    }
    if (!improved)
    {
      break;
    }
  }
  if (changed)
  {
    for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    {
      this->Turns[f] = Mod(this->Turns[f] + turn[this->PartOf(f)], n);
    }
  }
  return changed;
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

// The terminals' graph: per vertex its super-node (the vertices of a set of
// holes together; every boundary vertex in the sink), per super-node its
// holonomy and whether it holds an odd curve vertex (an open end).
struct FlowTerminals
{
  int Sink = -1;
  std::vector<int> Of;
  std::vector<int> Holonomy;
  std::vector<char> CurveEnd;
  std::vector<char> Terminal;
  std::vector<int> CurveDegree;
  int TerminalCount = 0;

  // Terminal and TerminalCount again from the holonomies: every used node
  // but the sink whose holonomy is not a whole turn.
  void CountTerminals(const SurfaceMesh& mesh, int symmetry)
  {
    this->TerminalCount = 0;
    for (int v = 0; v < mesh.NumberOfVertices(); ++v)
    {
      this->Terminal[v] = mesh.IsUsedVertex(v) && this->Of[v] == v && v != this->Sink &&
        Mod(this->Holonomy[v], symmetry) != 0;
      this->TerminalCount += this->Terminal[v];
    }
  }
};

namespace
{


// What a cut costs along each edge (see the class description).
struct CutCost
{
  const SurfaceMesh* Mesh = nullptr;
  const std::vector<Vec3>* Field = nullptr;
  const std::vector<signed char>* Curves = nullptr;
  const std::vector<int>* Of = nullptr;
  std::vector<double> Clearance;
  std::vector<double> EndDistance;
  double AlignedCost = 0.05, CurveWeight = 10.0, NearCurveCost = 0.0, CurveClearance = 0.0;
  int N = 2;
  // Per edge non-zero where a cut costs as much as leaving a curve edge (or null).
  const BigVector<char>* Avoid = nullptr;

  // |sin| of the angle of direction t to the field's line at v (of twice it,
  // to a cross's arms): linear near the field, so that a cut does not trade
  // a shallow drift off the field line for a shorter path.
  double Misalignment(int v, const Vec3& t) const
  {
    const Vec3& n = this->Mesh->VertexNormal(v);
    const Vec3 tangent = t - t.dot(n) * n;
    const double len = tangent.norm();
    const double c = len > 0.0 ? tangent.dot((*this->Field)[v]) / len : 0.0;
    const double s2 = std::max(0.0, 1.0 - c * c);
    return std::sqrt(this->N == 4 ? 4.0 * s2 * (1.0 - s2) : s2);
  }
  // Cost of edge e crossed along unit direction dir (the mean of the edge's
  // and, for the routed paths, the previous edge's direction). A path of
  // single edges can only follow the field to within the angle between the
  // mesh's edges (about 30 degrees): the paths that join the terminals are
  // chosen with the misalignment squared (forgiving near the field), then
  // routed again with it as it is, each edge taken with the previous one.
  double operator()(int e, const Vec3& dir, bool squared = false) const
  {
    const SurfaceMesh& mesh = *this->Mesh;
    const int h = mesh.EdgeHalfEdgeOf(e);
    const int i = mesh.From(h), j = mesh.To(h);
    if ((*this->Of)[i] == (*this->Of)[j])
    {
      return 0.0;
    }
    return this->OfLength(e, i, j, EdgeLength(mesh, h), dir, squared);
  }
  // The same, for edge e from i to j (either way) of the given length.
  double OfLength(int e, int i, int j, double length, const Vec3& dir, bool squared) const
  {
    if (this->Dear(e))
    {
      return length * this->CurveWeight;
    }
    double mis =
      this->Field->empty() ? 1.0 : 0.5 * (this->Misalignment(i, dir) + this->Misalignment(j, dir));
    mis = squared ? mis * mis : mis;
    double factor = this->AlignedCost + (1.0 - this->AlignedCost) * mis;
    if (!this->Clearance.empty())
    {
      // Near a curve, but not near the curve ends that cuts start from.
      const double d = std::min(this->Clearance[i], this->Clearance[j]);
      const double end = std::min(this->EndDistance[i], this->EndDistance[j]);
      factor *= 1.0 +
        this->NearCurveCost * std::max(0.0, 1.0 - d / this->CurveClearance) *
          std::min(1.0, end / this->CurveClearance);
    }
    return length * factor;
  }
  // Edge e costs CurveWeight per unit length in any direction: a curve
  // edge, or one the plan avoids.
  bool Dear(int e) const
  {
    return (!this->Curves->empty() && (*this->Curves)[e]) || (this->Avoid && (*this->Avoid)[e]);
  }
  double operator()(int e) const
  {
    const int h = this->Mesh->EdgeHalfEdgeOf(e);
    const Vec3 d = this->Mesh->Point(this->Mesh->To(h)) - this->Mesh->Point(this->Mesh->From(h));
    return (*this)(e, d.normalized(), true);
  }
};

FlowTerminals FindFlowTerminals(const SurfaceMesh& mesh, const BigVector<char>& holes,
  const BigVector<signed char>& wanted, const std::vector<signed char>& curveEdges, int n)
{
  const int nv = mesh.NumberOfVertices();
  FlowTerminals nodes;
  UnionFind sets(nv + 1);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    if (holes[f])
    {
      const Triangle& t = mesh.Face(f);
      sets.Join(t[0], t[1]);
      sets.Join(t[0], t[2]);
    }
  }
  for (int v = 0; v < nv; ++v)
  {
    if (mesh.IsUsedVertex(v) && mesh.IsBoundaryVertex(v))
    {
      sets.Join(v, nv);
    }
  }
  nodes.Of.resize(nv + 1);
  for (int v = 0; v <= nv; ++v)
  {
    nodes.Of[v] = sets.Find(v);
  }
  nodes.Sink = nodes.Of[nv];
  // Holonomy: the wanted turns summed counter-clockwise around each vertex
  // (links inside a super-node cancel). Going round From(h) counter-clockwise
  // crosses h from its twin's face to its own.
  nodes.Holonomy.assign(nv + 1, 0);
  nodes.CurveEnd.assign(nv + 1, 0);
  nodes.Terminal.assign(nv + 1, 0);
  nodes.CurveDegree.assign(nv, 0);
  for (int h = 0; h < 3 * mesh.NumberOfFaces(); ++h)
  {
    const int t = mesh.Twin(h);
    if (t >= 0 && wanted[t] >= 0)
    {
      nodes.Holonomy[nodes.Of[mesh.From(h)]] += wanted[t];
    }
  }
  for (int e = 0; e < mesh.NumberOfEdges() && !curveEdges.empty(); ++e)
  {
    if (curveEdges[e])
    {
      const int h = mesh.EdgeHalfEdgeOf(e);
      ++nodes.CurveDegree[mesh.From(h)];
      ++nodes.CurveDegree[mesh.To(h)];
    }
  }
  for (int v = 0; v < nv; ++v)
  {
    const int r = nodes.Of[v];
    nodes.CurveEnd[r] = nodes.CurveEnd[r] || nodes.CurveDegree[v] % 2 == 1;
  }
  for (int v = 0; v < nv; ++v)
  {
    if (mesh.IsUsedVertex(v) && nodes.Of[v] == v && v != nodes.Sink &&
      Mod(nodes.Holonomy[v], n) != 0)
    {
      nodes.Terminal[v] = 1;
      ++nodes.TerminalCount;
    }
  }
  return nodes;
}

// The rings of neighbours around a path that its route search may use.
constexpr int kCorridorRings = 8;

// The cheapest path from super-node a to super-node b with the cost of each
// edge taken along the mean of its direction and the previous edge's, so
// that a path along the field alternates its mesh edges finely rather than
// running a long way on one and then on the other (a staircase). Searched
// within kCorridorRings edge rings of the given path; returns the vertices
// in order, or the given path if nothing better is found.
// What RoutePath keeps between calls, so that a call costs its own
// neighbourhood, not the mesh: per mesh vertex its index among the searched
// vertices (-1 outside; reset after each call), and buffers.
struct RouteScratch
{
  explicit RouteScratch(int vertices)
    : Local(vertices, -1)
    , CostAt(vertices, -1)
  {
  }
  std::vector<int> Local;
  std::vector<int> Vertices; // the path's, then ring after ring of neighbours
  // Per ring r of the corridor (0: the path), the index in Vertices after
  // it, so that local index k is in the first ring r with k < RingStart[r].
  std::vector<int> RingStart;
  std::vector<int> SlotStart; // per searched vertex: its first state slot
  std::vector<int> Best;      // per slot: the state, or -1
  struct State
  {
    double Cost;
    int Vertex, Edge, Previous, Slot;
  };
  std::vector<State> States;
  std::vector<std::pair<double, int>> Heap;
  // Per slot of a searched vertex (its spoke k at slot 1 + k): the unit
  // direction to that neighbour and the edge's length, made when the vertex
  // is first expanded (Known), the same values as made at each use.
  std::vector<Vec3> SpokeDirection;
  std::vector<double> SpokeLength;
  std::vector<char> Known; // per searched vertex
  // Edge costs made by the searches since ForgetCosts, per state and spoke:
  // the cost of leaving vertex v, reached along its spoke back (-1: a
  // start), by its spoke k off the Dear edges is a function of (v, back, k)
  // alone (the edge's direction, the previous edge's and the cost's tables,
  // the same in every plan), so a route that is searched again around its
  // first route, the other routes and the next plans' routes meet the same
  // values. Per mesh vertex its row block in Costs (-1: none); NaN: not
  // made yet.
  std::vector<int> CostAt;
  std::vector<int> CostVertices;
  std::vector<double> Costs;

  // The costs of vertex v's spokes k when reached along spoke back.
  double* CostRow(const SurfaceMesh& mesh, int v, int back)
  {
    const int spokes = mesh.NumberOfSpokes(v);
    int at = this->CostAt[v];
    if (at < 0)
    {
      at = static_cast<int>(this->Costs.size());
      this->CostAt[v] = at;
      this->CostVertices.push_back(v);
      this->Costs.resize(this->Costs.size() + static_cast<size_t>(spokes + 1) * spokes,
        std::numeric_limits<double>::quiet_NaN());
    }
    return this->Costs.data() + at + static_cast<size_t>(back + 1) * spokes;
  }
  // To bound the memory (kRememberedCosts).
  void ForgetCosts()
  {
    for (int v : this->CostVertices)
    {
      this->CostAt[v] = -1;
    }
    this->CostVertices.clear();
    this->Costs.clear();
  }

  // The searched vertices (the path and eight rings of neighbours around
  // it) and their state slots. States: (vertex, the edge it was reached by);
  // the cost of an edge depends on the previous one. A vertex's slots: one
  // for no edge (a start), then one per spoke, the edge to that neighbour.
  void Gather(const SurfaceMesh& mesh, const std::vector<int>& path)
  {
    this->Vertices.clear();
    auto add = [this](int v) {
      if (this->Local[v] < 0)
      {
        this->Local[v] = static_cast<int>(this->Vertices.size());
        this->Vertices.push_back(v);
      }
    };
    for (int v : path)
    {
      add(v);
    }
    this->RingStart.assign(1, static_cast<int>(this->Vertices.size()));
    for (int r = 0, begin = 0; r < kCorridorRings; ++r)
    {
      const int end = static_cast<int>(this->Vertices.size());
      for (int k = begin; k < end; ++k)
      {
        for (int s = 0; s < mesh.NumberOfSpokes(this->Vertices[k]); ++s)
        {
          add(mesh.Spoke(this->Vertices[k], s));
        }
      }
      begin = end;
      this->RingStart.push_back(static_cast<int>(this->Vertices.size()));
    }
    const size_t n = this->Vertices.size();
    this->SlotStart.resize(n + 1);
    this->SlotStart[0] = 0;
    for (size_t k = 0; k < n; ++k)
    {
      this->SlotStart[k + 1] = this->SlotStart[k] + 1 + mesh.NumberOfSpokes(this->Vertices[k]);
    }
    this->Best.assign(this->SlotStart.back(), -1);
    this->SpokeDirection.resize(this->SlotStart.back());
    this->SpokeLength.resize(this->SlotStart.back());
    this->Known.assign(n, 0);
  }

  // A searched vertex's spokes, once: directions and lengths, computed as
  // (Point(w) - Point(v)).normalized() and EdgeLength would (the length of
  // w - v and of v - w are the same bits, and so is a negated direction).
  void KnowSpokes(const SurfaceMesh& mesh, int v)
  {
    const int at = this->Local[v];
    if (this->Known[at])
    {
      return;
    }
    this->Known[at] = 1;
    const int first = this->SlotStart[at] + 1;
    const Vec3 p = mesh.Point(v);
    for (int k = 0; k < mesh.NumberOfSpokes(v); ++k)
    {
      const Vec3 t = mesh.Point(mesh.Spoke(v, k)) - p;
      this->SpokeLength[first + k] = t.norm();
      this->SpokeDirection[first + k] = t.normalized();
    }
  }
};

// Long by design: one label-setting search over (vertex, incoming spoke)
// states whose inline heap, pruning bound and path read-back share the state
// table and the scratch buffers; split, the hot loop would pass them all.
// read: the vertices whose edges' costs the search reads (those it
// expands) are added to it.
// bound: a cost that the route found is known not to exceed (the cost of a
// path in the searched vertices from a to b, made as the search makes it):
// states dearer than that are not kept (they would never be expanded: the
// same route). found: the route's cost (HUGE_VAL where the path is returned).
// reach: the farthest ring of the corridor that the route uses (0: all on
// the path).
std::vector<int> RoutePath(const SurfaceMesh& mesh, const SpokeTable& spokes,
  const CutCost& cost, const std::vector<int>& path, int a, int b, RouteScratch& scratch,
  std::vector<int>& read, double bound, double& foundCost, int& reach)
{
  const std::vector<int>& of = *cost.Of;
  std::vector<int>& local = scratch.Local;
  std::vector<int>& vertices = scratch.Vertices;
  scratch.Gather(mesh, path);
  // The slot of (v, reached along the spoke of v with index back), back = -1
  // for a start.
  auto slot = [&](int v, int back) { return scratch.SlotStart[local[v]] + 1 + back; };
  using State = RouteScratch::State;
  using Item = std::pair<double, int>;
  std::vector<State>& states = scratch.States;
  states.clear();
  // A binary heap on the scratch buffer (std::priority_queue's operations,
  // so the same order of pops).
  std::vector<Item>& heapItems = scratch.Heap;
  heapItems.clear();
  const std::greater<Item> later;
  auto push = [&](int v, int back, int e, int previous, double c) {
    const int at = slot(v, back);
    if (c > bound || (scratch.Best[at] >= 0 && states[scratch.Best[at]].Cost <= c))
    {
      return;
    }
    states.push_back({ c, v, e, previous, at });
    scratch.Best[at] = static_cast<int>(states.size()) - 1;
    heapItems.emplace_back(c, static_cast<int>(states.size()) - 1);
    std::push_heap(heapItems.begin(), heapItems.end(), later);
  };
  for (int v : vertices)
  {
    if (of[v] == a)
    {
      push(v, -1, -1, -1, 0.0);
    }
  }
  // Below what cost(e, dir) gives per unit length for any direction (the
  // factor is at least min(AlignedCost, 1), and CurveWeight on the curves),
  // with room for rounding.
  const double cheapest =
    std::max(0.0, 0.5 * std::min({ cost.AlignedCost, 1.0, cost.CurveWeight }));
  int found = -1;
  while (!heapItems.empty())
  {
    const Item top = heapItems.front();
    std::pop_heap(heapItems.begin(), heapItems.end(), later);
    heapItems.pop_back();
    const State s = states[top.second];
    if (scratch.Best[s.Slot] != top.second)
    {
      continue;
    }
    if (of[s.Vertex] == b)
    {
      found = top.second;
      break;
    }
    const int at = local[s.Vertex];
    const int first = scratch.SlotStart[at] + 1;
    const int count = mesh.NumberOfSpokes(s.Vertex);
    if (!scratch.Known[at])
    {
      read.push_back(s.Vertex);
    }
    scratch.KnowSpokes(mesh, s.Vertex);
    const Vec3* spokeDirection = scratch.SpokeDirection.data() + first;
    const double* spokeLength = scratch.SpokeLength.data() + first;
    // The edge it was reached by, from its other end: minus the direction
    // to that end (s.Slot is the slot of that spoke).
    Vec3 previousDirection = Vec3::Zero();
    if (s.Edge >= 0 && s.Slot >= first)
    {
      previousDirection = -spokeDirection[s.Slot - first];
    }
    else if (s.Edge >= 0) // not reached along a spoke of its own (never on a valid one-ring)
    {
      const int h = mesh.EdgeHalfEdgeOf(s.Edge);
      const int from = mesh.From(h) == s.Vertex ? mesh.To(h) : mesh.From(h);
      previousDirection = (mesh.Point(s.Vertex) - mesh.Point(from)).normalized();
    }
    // The state's slot fixes its previous direction but where it was not
    // reached along a spoke of its own: no remembered costs there.
    double* known =
      s.Edge < 0 || s.Slot >= first ? scratch.CostRow(mesh, s.Vertex, s.Slot - first) : nullptr;
    const int of0 = of[s.Vertex];
    for (int k = 0; k < count; ++k)
    {
      const int w = mesh.Spoke(s.Vertex, k);
      if (local[w] < 0)
      {
        continue;
      }
      // A state that cannot beat its slot's best even at the cheapest an
      // edge can cost is dropped before its cost is made (push would drop it).
      const int target = slot(w, spokes.BackIndex(s.Vertex, k));
      const double least = of0 == of[w] ? s.Cost : s.Cost + spokeLength[k] * cheapest;
      if (least > bound ||
        (scratch.Best[target] >= 0 && states[scratch.Best[target]].Cost <= least))
      {
        continue;
      }
      // cost.OfLength(e, s.Vertex, w, ...): what it gives a Dear edge, or
      // the remembered cost.
      const int e = spokes.Edge(s.Vertex, k);
      double c = 0.0;
      if (of0 != of[w] && cost.Dear(e))
      {
        c = spokeLength[k] * cost.CurveWeight;
      }
      else if (of0 != of[w])
      {
        c = known ? known[k] : std::numeric_limits<double>::quiet_NaN();
        if (std::isnan(c))
        {
          const Vec3& d = spokeDirection[k];
          const Vec3 mean = (previousDirection + d).normalized();
          c = cost.OfLength(e, s.Vertex, w, spokeLength[k], mean.allFinite() ? mean : d, false);
          if (known)
          {
            known[k] = c;
          }
        }
      }
      push(w, spokes.BackIndex(s.Vertex, k), e, top.second, s.Cost + c);
    }
  }
  foundCost = HUGE_VAL;
  reach = 0;
  std::vector<int> routed;
  for (int s = found; s >= 0; s = states[s].Previous)
  {
    routed.push_back(states[s].Vertex);
    const int k = local[states[s].Vertex];
    while (reach < kCorridorRings && k >= scratch.RingStart[reach])
    {
      ++reach;
    }
  }
  for (int v : vertices)
  {
    local[v] = -1;
  }
  if (found < 0)
  {
    return path;
  }
  foundCost = states[found].Cost;
  std::reverse(routed.begin(), routed.end());
  return routed;
}
}

namespace
{
// The vertex next to curve end v along its curve (-1: none).
int CurveNeighbour(const SurfaceMesh& mesh, const std::vector<signed char>& curveEdges, int v)
{
  for (int k = 0; k < mesh.NumberOfSpokes(v); ++k)
  {
    const int u = mesh.Spoke(v, k);
    int h = mesh.FindHalfEdge(v, u);
    h = h >= 0 ? h : mesh.FindHalfEdge(u, v);
    if (curveEdges[mesh.EdgeOf(h)])
    {
      return u;
    }
  }
  return -1;
}

// path on from its last vertex along the shortest path to the nearest curve.
void ExtendToCurve(const SurfaceMesh& mesh, const EdgeDijkstra& nearest, std::vector<int>& path)
{
  for (int u = path.back(), e = nearest.ParentEdge[u]; e >= 0; e = nearest.ParentEdge[u])
  {
    const int h = mesh.EdgeHalfEdgeOf(e);
    u = mesh.From(h) == u ? mesh.To(h) : mesh.From(h);
    path.push_back(u);
  }
}
}

void FlowRegions::TraceContinuations(const SurfaceMesh& mesh, const std::vector<Vec3>& field,
  const std::vector<signed char>& curveEdges, const Options& options, FlowTerminals& nodes,
  const EdgeDijkstra& nearest)
{
  const std::vector<double>& clearance = nearest.Distance;
  // Each open end of a curve continues along the field, the streamline that
  // goes on from the curve's last edge, until it reaches the boundary, a
  // singularity (a hole), a curve or an earlier continuation, or
  // ContinuationLength. Its end takes over the curve end's holonomy: done at
  // the boundary, cancelled by a +-1/2 singularity or another end, left for
  // the Steiner forest elsewhere.
  const int nv = mesh.NumberOfVertices();
  if (field.empty())
  {
    return;
  }
  std::vector<char> traced(mesh.NumberOfFaces(), 0);
  StreamlineOptions trace;
  trace.Symmetry = this->N;
  trace.MaximumLength = options.ContinuationLength;
  for (int v = 0; v < nv; ++v)
  {
    // An open end not yet resolved (an earlier continuation may have ended here).
    const int r = nodes.Of[v];
    if (nodes.CurveDegree[v] != 1 || r != v || !nodes.Terminal[r] ||
      Mod(nodes.Holonomy[r], this->N) == 0)
    {
      continue;
    }
    const int w = CurveNeighbour(mesh, curveEdges, v);
    if (w < 0)
    {
      continue;
    }
    // Stop on reaching a curve: crossing one of its edges, or coming within
    // a third of CurveClearance of one (a continuation must not run along a
    // curve: its cut would take the curve's turn away, or leave a sliver
    // between them), once clear of the curve's own end.
    const Vec3 from = mesh.Point(v);
    const double near = clearance.empty() ? 0.0 : options.CurveClearance / 3.0;
    const double clear = std::max(1.5 * mesh.MeanEdgeLength(), 2.0 * near);
    auto stop = [&](int h) {
      const int g = SurfaceMesh::FaceOf(mesh.Twin(h));
      const int a = mesh.From(h), b = mesh.To(h);
      const bool touches = nodes.CurveDegree[a] > 0 || nodes.CurveDegree[b] > 0 ||
        (near > 0.0 && std::min(clearance[a], clearance[b]) < near);
      const bool away =
        (mesh.Point(a) - from).norm() > clear && (mesh.Point(b) - from).norm() > clear;
      return this->Holes[g] || traced[g] || curveEdges[mesh.EdgeOf(h)] != 0 || (touches && away);
    };
    const Streamline line =
      TraceStreamline(mesh, field, v, mesh.Point(v) - mesh.Point(w), stop, trace);
    if (line.Vertices.size() < 2)
    {
      continue;
    }
    for (int f : line.Faces)
    {
      traced[f] = 1;
    }
    // Stopped short of a curve: on along the shortest path to it, so that
    // the continuation ends on the curve (where another end may cancel it).
    std::vector<int> path = line.Vertices;
    if (line.Reason == Streamline::End::Stopped && !clearance.empty() &&
      nodes.CurveDegree[path.back()] == 0 && clearance[path.back()] < options.CurveClearance)
    {
      ExtendToCurve(mesh, nearest, path);
    }
    for (size_t k = 0; k + 1 < path.size(); ++k)
    {
      int h = mesh.FindHalfEdge(path[k], path[k + 1]);
      h = h >= 0 ? h : mesh.FindHalfEdge(path[k + 1], path[k]);
      this->Deferred[mesh.EdgeOf(h)] = 1;
      this->Continues[mesh.EdgeOf(h)] = 1;
    }
    const int end = nodes.Of[path.back()];
    nodes.Holonomy[end] += nodes.Holonomy[r];
    nodes.Holonomy[r] = 0;
    nodes.CurveEnd[end] = 1;
  }
  nodes.CountTerminals(mesh, this->N);
}

namespace {

// The cut cost of ChooseCuts' options, with the distances from the curves
// (and from their ends) when cuts near curves cost more; nearest: the
// search from the curves, within CurveClearance (kept for the continuations).
CutCost MakeCutCost(const SurfaceMesh& mesh,
  const SpokeTable& spokes,
  const std::vector<Vec3>& field,
  const std::vector<signed char>& curveEdges,
  const FlowRegions::Options& options,
  const FlowTerminals& nodes,
  int n,
  const ParallelFor& parallelFor,
  EdgeDijkstra& nearest)
{
  CutCost cost;
  cost.Mesh = &mesh;
  cost.Field = &field;
  cost.Curves = &curveEdges;
  cost.Of = &nodes.Of;
  cost.AlignedCost = options.AlignedCost;
  cost.CurveWeight = options.CurveWeight;
  cost.N = n;
  if (!(options.CurveClearance > 0.0 && options.NearCurveCost > 0.0 && !curveEdges.empty()))
  {
    return cost;
  }
  std::vector<int> onCurve, ends;
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    if (nodes.CurveDegree[v] > 0)
    {
      onCurve.push_back(v);
    }
    if (nodes.CurveDegree[v] % 2 == 1)
    {
      ends.push_back(v);
    }
  }
  // The edges' lengths once, in order (the searches would fetch each edge's
  // end points from the faces at every relaxation: a cache miss each).
  std::vector<double> lengths(mesh.NumberOfEdges());
  parallelFor(mesh.NumberOfEdges(), [&](int first, int last) {
    for (int e = first; e < last; ++e)
    {
      lengths[e] = EdgeLength(mesh, mesh.EdgeHalfEdgeOf(e));
    }
  });
  auto length = [&](int e) { return lengths[e]; };
  // The two searches are independent (each writes its own tables): side by
  // side through parallelFor, the same result as one after the other.
  EdgeDijkstra fromEnds;
  parallelFor(2, [&](int first, int last) {
    for (int k = first; k < last; ++k)
    {
      EdgeDijkstra& search = k == 0 ? nearest : fromEnds;
      search.Run(mesh, spokes, k == 0 ? onCurve : ends, {}, length, options.CurveClearance);
    }
  });
  cost.Clearance = nearest.Distance;
  cost.EndDistance = std::move(fromEnds.Distance);
  cost.NearCurveCost = options.NearCurveCost;
  cost.CurveClearance = options.CurveClearance;
  return cost;
}

// The Steiner forest's bridges (Mehlhorn): the terminals' (and the
// boundary's) Voronoi cells on the mesh edges (cells), then the cheapest
// edges between two cells in Kruskal order, merging while either side's
// holonomy is not yet zero (and it has no boundary), with each edge's cost
// given (edgeCost: CutCost's, made once). Returns the chosen bridge edges in
// order; holdsEnd: per super-node root, whether its merged component holds a
// curve end; components: the merges. raised: when cells holds the search of
// the same sources before the costs of these edges went up (a replan), the
// search is only made again where they change it (EdgeDijkstra::Raise).
std::vector<int> ChooseBridges(const SurfaceMesh& mesh,
  const SpokeTable& spokes,
  const std::vector<double>& edgeCost,
  const FlowTerminals& nodes,
  int n,
  EdgeDijkstra& cells,
  UnionFind& components,
  std::vector<char>& holdsEnd,
  const std::vector<int>* raised = nullptr)
{
  const int nv = mesh.NumberOfVertices();
  const int ne = mesh.NumberOfEdges();
  if (raised && cells.Distance.size() == static_cast<size_t>(nv))
  {
    cells.Raise(mesh, spokes, *raised, [&](int e) { return edgeCost[e]; });
  }
  else
  {
    std::vector<int> sources, sourceIds;
    for (int v = 0; v < nv; ++v)
    {
      const int r = nodes.Of[v];
      if (mesh.IsUsedVertex(v) && (nodes.Terminal[r] || r == nodes.Sink))
      {
        sources.push_back(v);
        sourceIds.push_back(r);
      }
    }
    cells.Run(mesh, spokes, sources, sourceIds, [&](int e) { return edgeCost[e]; });
  }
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
        { cells.Distance[mesh.From(h)] + edgeCost[e] + cells.Distance[mesh.To(h)], e });
    }
  }
  std::sort(bridges.begin(), bridges.end());
  std::vector<int> sum(nodes.Holonomy);
  std::vector<char> free(nv + 1, 0);
  holdsEnd = nodes.CurveEnd;
  free[nodes.Sink] = 1;
  auto active = [&](int r) { return !free[r] && Mod(sum[r], n) != 0; };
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
  return chosen;
}

// The vertices from the bridge edge's ends back to their cells' sources, in
// order (from one source over the bridge to the other).
std::vector<int> BridgePath(const SurfaceMesh& mesh, const EdgeDijkstra& cells, int bridge)
{
  const int h = mesh.EdgeHalfEdgeOf(bridge);
  std::vector<int> path;
  auto back = [&](int v) {
    for (int p = cells.ParentEdge[v];; p = cells.ParentEdge[v])
    {
      path.push_back(v);
      if (p < 0)
      {
        break;
      }
      const int ph = mesh.EdgeHalfEdgeOf(p);
      v = mesh.From(ph) == v ? mesh.To(ph) : mesh.From(ph);
    }
  };
  back(mesh.From(h));
  std::reverse(path.begin(), path.end());
  back(mesh.To(h));
  return path;
}

// A route an earlier plan found for a bridge path, and the vertices its
// searches read (the costs of their edges made the route).
struct KnownRoute
{
  std::vector<int> Routed;
  std::vector<int> Read;
  double Cost = HUGE_VAL;
  int Reach = 0; // the farthest ring of its corridor the route uses
};

// The most edge costs a route scratch keeps between routes (8 MiB; a
// corridor takes a few thousand): past that it starts again.
constexpr size_t kRememberedCosts = size_t(1) << 20;

// Each chosen bridge with the shortest paths behind it joins two terminals
// (or one and the boundary), routed again with the turn-aware cost until it
// settles (the first route may lie further off than one corridor) where it
// strayed more than two rings from the path. The
// routes are independent (each reads the costs and the search only), so they
// run in parallel, each chunk with scratch from a pool (per-vertex tables
// reset after every call: any scratch gives the same route). A path that
// an earlier plan routed with the same costs around it (known) takes that
// route without a search. Returns per bridge its route's vertices; ends: its
// two super-nodes; searched: per bridge the paths it routed with a search,
// each with its route and the vertices the search read; pool: the scratch
// (kept for the next plan's routes).
std::vector<std::vector<int>> RouteBridges(const SurfaceMesh& mesh,
  const SpokeTable& spokes,
  const CutCost& cost,
  const FlowTerminals& nodes,
  const EdgeDijkstra& cells,
  const std::vector<int>& chosen,
  const std::map<std::vector<int>, KnownRoute>& known,
  const ParallelFor& parallelFor,
  std::vector<std::unique_ptr<RouteScratch>>& pool,
  std::vector<std::pair<int, int>>& ends,
  std::vector<std::vector<std::pair<std::vector<int>, KnownRoute>>>& searched)
{
  const int routeCount = static_cast<int>(chosen.size());
  std::vector<std::vector<int>> routes(routeCount);
  ends.assign(routeCount, { -1, -1 });
  searched.assign(routeCount, {});
  std::mutex poolMutex;
  parallelFor(routeCount, [&](int first, int last) {
    std::unique_ptr<RouteScratch> scratch;
    {
      std::lock_guard<std::mutex> lock(poolMutex);
      if (!pool.empty())
      {
        scratch = std::move(pool.back());
        pool.pop_back();
      }
    }
    if (!scratch)
    {
      scratch.reset(new RouteScratch(mesh.NumberOfVertices()));
    }
    for (int r = first; r < last; ++r)
    {
      if (scratch->Costs.size() > kRememberedCosts)
      {
        scratch->ForgetCosts();
      }
      std::vector<int> input = BridgePath(mesh, cells, chosen[r]);
      const int a = nodes.Of[input.front()], b = nodes.Of[input.back()];
      ends[r] = { a, b };
      // The route of a path (its cost: the next search's bound: the route
      // is a path there).
      double routedCost = HUGE_VAL;
      int reach = 0;
      auto route = [&](const std::vector<int>& path) {
        const auto it = known.find(path);
        if (it != known.end())
        {
          routedCost = it->second.Cost;
          reach = it->second.Reach;
          return it->second.Routed;
        }
        KnownRoute found;
        found.Routed = RoutePath(mesh, spokes, cost, path, a, b, *scratch, found.Read,
          routedCost, found.Cost, found.Reach);
        routedCost = found.Cost;
        reach = found.Reach;
        searched[r].emplace_back(path, found);
        return found.Routed;
      };
      std::vector<int> routed = route(input);
      for (int pass = 0; pass < 3; ++pass)
      {
        // Routed again around the route, unless it came out as it went in
        // (the same search) or stayed within a quarter of its corridor, two
        // rings: on the benchmark shapes and twelve public meshes, 6 048 of
        // 6 496 searches again were such, and every one of them gave its
        // route back unchanged (the 7 that moved had gone 3 rings or more).
        if (routed == input || reach <= kCorridorRings / 4)
        {
          break;
        }
        std::vector<int> again = route(routed);
        if (again == routed)
        {
          break;
        }
        input.swap(routed);
        routed.swap(again);
      }
      routes[r] = std::move(routed);
    }
    std::lock_guard<std::mutex> lock(poolMutex);
    pool.push_back(std::move(scratch));
  });
  return routes;
}

}

// What the cut choice keeps from plan to plan: what the edges that re-plans
// avoid do not change (the spoke table, the terminals after the
// continuations and the cuts these made, the searches from the curves and
// their ends, the edge costs off the avoided edges), and the routes found so
// far with the vertices their searches read, so that a re-plan searches
// again only the routes with a newly avoided edge around them.
struct CutPlanning
{
  bool Ready = false;
  int TerminalCount = 0; // before the continuations
  std::unique_ptr<SpokeTable> Spokes;
  FlowTerminals Nodes; // after the continuations
  EdgeDijkstra Nearest;
  CutCost Cost;
  BigVector<char> Deferred, Continues; // the continuations' edges
  std::vector<double> EdgeCost;        // empty until the first bridges
  BigVector<char> Costed;              // per edge: avoided when EdgeCost was made
  // The edges whose cost the last UpdateEdgeCosts raised, and whether Cells
  // holds the search with the costs before (then only those need it again).
  std::vector<int> Raised;
  bool CellsBeforeRaise = false;
  std::map<std::vector<int>, KnownRoute> Routes; // by the path routed
  // Buffers: the search for the bridges, the routes' scratch.
  EdgeDijkstra Cells;
  std::vector<std::unique_ptr<RouteScratch>> Scratch;
};

namespace {
// Each edge's cost once (the search meets an edge from both ends, the
// bridges once more); again only where the edges avoided grew, and the
// routes whose searches read those go.
void UpdateEdgeCosts(const SurfaceMesh& mesh,
  const BigVector<char>& avoid,
  const ParallelFor& parallelFor,
  CutPlanning& planning)
{
  const int ne = mesh.NumberOfEdges();
  const CutCost& cost = planning.Cost;
  std::vector<double>& edgeCost = planning.EdgeCost;
  if (edgeCost.empty())
  {
    edgeCost.resize(ne);
    parallelFor(ne, [&](int first, int last) {
      for (int e = first; e < last; ++e)
      {
        edgeCost[e] = cost(e);
      }
    });
    planning.Costed.assign(ne, 0);
  }
  std::vector<char> dear(mesh.NumberOfVertices(), 0);
  bool grew = false;
  planning.Raised.clear();
  for (int e = 0; e < ne && cost.Avoid; ++e)
  {
    if (avoid[e] && !planning.Costed[e])
    {
      planning.Costed[e] = 1;
      const double before = edgeCost[e];
      edgeCost[e] = cost(e);
      planning.Raised.push_back(e);
      // Avoiding an edge only ever raises its cost; were it to fall, the
      // bridges' search would have to start again.
      planning.CellsBeforeRaise = planning.CellsBeforeRaise && edgeCost[e] >= before;
      const int h = mesh.EdgeHalfEdgeOf(e);
      dear[mesh.From(h)] = dear[mesh.To(h)] = 1;
      grew = true;
    }
  }
  for (auto it = planning.Routes.begin(); grew && it != planning.Routes.end();)
  {
    const std::vector<int>& read = it->second.Read;
    bool stale = std::any_of(read.begin(), read.end(), [&](int v) { return dear[v]; });
    it = stale ? planning.Routes.erase(it) : std::next(it);
  }
}
}

void FlowRegions::ChooseCuts(const SurfaceMesh& mesh,
  const std::vector<Vec3>& field,
  const std::vector<signed char>& curveEdges,
  const Options& options,
  const ParallelFor& parallelFor,
  CutPlanning& planning)
{
  const int ne = mesh.NumberOfEdges();
  if (!planning.Ready)
  {
    planning.Ready = true;
    this->Deferred.assign(ne, 0);
    this->Continues.assign(ne, 0);
    FlowTerminals& nodes = planning.Nodes;
    if (this->N != 1)
    {
      nodes = FindFlowTerminals(mesh, this->Holes, this->Wanted, curveEdges, this->N);
      planning.TerminalCount = nodes.TerminalCount;
    }
    if (nodes.TerminalCount > 0)
    {
      planning.Spokes.reset(new SpokeTable(mesh));
      planning.Cost = MakeCutCost(mesh, *planning.Spokes, field, curveEdges, options, nodes,
        this->N, parallelFor, planning.Nearest);
      if (options.ContinuationLength > 0.0)
      {
        this->TraceContinuations(mesh, field, curveEdges, options, nodes, planning.Nearest);
      }
    }
    planning.Deferred = this->Deferred;
    planning.Continues = this->Continues;
  }
  else
  {
    this->Deferred = planning.Deferred;
    this->Continues = planning.Continues;
  }
  this->TerminalCount = planning.TerminalCount;
  const FlowTerminals& nodes = planning.Nodes;
  if (nodes.TerminalCount == 0)
  {
    return;
  }
  const SpokeTable& spokes = *planning.Spokes;
  CutCost& cost = planning.Cost;
  cost.Avoid = this->Avoid.empty() ? nullptr : &this->Avoid;
  UpdateEdgeCosts(mesh, this->Avoid, parallelFor, planning);
  const std::vector<double>& edgeCost = planning.EdgeCost;
  EdgeDijkstra& cells = planning.Cells;
  UnionFind components(mesh.NumberOfVertices() + 1);
  std::vector<char> holdsEnd;
  const std::vector<int>* raised =
    planning.CellsBeforeRaise && options.ReuseSearch ? &planning.Raised : nullptr;
  const std::vector<int> chosen = ChooseBridges(
    mesh, spokes, edgeCost, nodes, this->N, cells, components, holdsEnd, raised);
  planning.CellsBeforeRaise = true;
  std::vector<std::pair<int, int>> ends;
  std::vector<std::vector<std::pair<std::vector<int>, KnownRoute>>> searched;
  const std::vector<std::vector<int>> routes = RouteBridges(
    mesh, spokes, cost, nodes, cells, chosen, planning.Routes, parallelFor, planning.Scratch, ends,
    searched);
  // The routes are crossed last by the propagation, marked in the order of
  // the bridges.
  for (size_t r = 0; r < routes.size(); ++r)
  {
    const std::vector<int>& routed = routes[r];
    const char kind = holdsEnd[components.Find(ends[r].first)];
    for (size_t k = 0; k + 1 < routed.size(); ++k)
    {
      int g = mesh.FindHalfEdge(routed[k], routed[k + 1]);
      g = g >= 0 ? g : mesh.FindHalfEdge(routed[k + 1], routed[k]);
      this->Deferred[mesh.EdgeOf(g)] = 1;
      this->Continues[mesh.EdgeOf(g)] = static_cast<char>(this->Continues[mesh.EdgeOf(g)] || kind);
    }
    for (auto& call : searched[r])
    {
      if (options.Replans > 0)
      {
        planning.Routes[std::move(call.first)] = std::move(call.second);
      }
    }
  }
}

void FlowRegions::Replan(const SurfaceMesh& mesh, const std::vector<Vec3>& field,
  const std::vector<signed char>& curveEdges, const Options& options,
  const ParallelFor& parallelFor, CutPlanning& planning)
{
  // A small region that joined a neighbour gave up the turn of the curves on
  // its boundary (a pocket between a curve and a cut one cell or so away from
  // it keeps its curve only as a region of its own). The cuts are chosen
  // again with the cut edges of such pockets as dear as curve edges, so that
  // they go around where they can, while that keeps more curve length.
  struct Kept
  {
    BigVector<int> Turns, Regions;
    BigVector<char> Deferred, Continues;
    int RegionCount = 0, MergedCount = 0, TerminalCount = 0;
    double Agreement = -1.0;
  } best;
  for (int replan = 0; this->MergedCount > 0 && this->Agreement < 1.0; ++replan)
  {
    if (replan >= options.Replans)
    {
      break;
    }
    bool more = false;
    if (this->Avoid.empty())
    {
      this->Avoid.assign(mesh.NumberOfEdges(), 0);
    }
    for (size_t e = 0; e < this->Pockets.size(); ++e)
    {
      more = more || (this->Pockets[e] && !this->Avoid[e]);
      this->Avoid[e] = static_cast<char>(this->Avoid[e] || this->Pockets[e]);
    }
    if (!more)
    {
      break;
    }
    if (this->Agreement > best.Agreement)
    {
      best.Turns = this->Turns;
      best.Regions = this->Regions;
      best.Deferred = this->Deferred;
      best.Continues = this->Continues;
      best.RegionCount = this->RegionCount;
      best.MergedCount = this->MergedCount;
      best.TerminalCount = this->TerminalCount;
      best.Agreement = this->Agreement;
    }
    // The same cuts as the plan before make the same plan again (its
    // pockets are avoided already): the plans end here, with that plan.
    const BigVector<char> deferred = this->Deferred, continues = this->Continues;
    this->ChooseCuts(mesh, field, curveEdges, options, parallelFor, planning);
    if (this->Deferred == deferred && this->Continues == continues)
    {
      break;
    }
    this->Plan(mesh, options);
  }
  if (this->Agreement <= best.Agreement)
  {
    this->Turns = std::move(best.Turns);
    this->Regions = std::move(best.Regions);
    this->Deferred = std::move(best.Deferred);
    this->Continues = std::move(best.Continues);
    this->RegionCount = best.RegionCount;
    this->MergedCount = best.MergedCount;
    this->TerminalCount = best.TerminalCount;
    this->Summarise(mesh);
  }
}

bool FlowRegions::Compute(const SurfaceMesh& mesh, const std::vector<Vec3>& faceDirections,
  const std::vector<char>& holes, const std::vector<Vec3>& field,
  const std::vector<signed char>& curveEdges, const Options& options, std::string& error,
  const ParallelFor& parallelFor)
{
  const int nf = mesh.NumberOfFaces();
  if (!CheckInputs(mesh, faceDirections, holes, field, curveEdges, options, error))
  {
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
  this->Avoid.clear();
  this->PlanAgreementValues.clear();
  CutPlanning planning;
  this->ChooseCuts(mesh, field, curveEdges, options, parallelFor, planning);
  this->Plan(mesh, options);
  this->Replan(mesh, field, curveEdges, options, parallelFor, planning);
  this->Avoid.clear();
  this->Pockets.clear();
  return true;
}

// Long by design: the breadth-first sweep, the holes' turns and the region
// numbering run in order over the same per-face turn and region arrays.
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
  this->PatternedRegionCount = this->RegionCount;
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

namespace
{
// Each region's area and perimeter (of the count regions), summed in face
// order; or only those of the regions flagged in only (the others are kept).
void MeasureRegions(const SurfaceMesh& mesh, const BigVector<int>& regions, int count,
  const std::vector<char>* only, std::vector<double>& area, std::vector<double>& perimeter)
{
  const int nf = mesh.NumberOfFaces();
  area.resize(count, 0.0);
  perimeter.resize(count, 0.0);
  for (int r = 0; r < count; ++r)
  {
    if (!only || (*only)[r])
    {
      area[r] = perimeter[r] = 0.0;
    }
  }
  for (int f = 0; f < nf; ++f)
  {
    const int r = regions[f];
    if (only && !(*only)[r])
    {
      continue;
    }
    area[r] += mesh.FaceArea(f);
    for (int k = 0; k < 3; ++k)
    {
      const int t = mesh.Twin(3 * f + k);
      if (t < 0 || regions[SurfaceMesh::FaceOf(t)] != r)
      {
        perimeter[r] += EdgeLength(mesh, 3 * f + k);
      }
    }
  }
}

// The regions below the minimum area or width (2 area / perimeter), smallest
// first, and their faces; false when there are none.
bool FindSmallRegions(const SurfaceMesh& mesh, const BigVector<int>& regions, int count,
  const std::vector<double>& area, const std::vector<double>& perimeter,
  const FlowRegions::Options& options, std::vector<int>& order,
  std::vector<std::vector<int>>& faces)
{
  const int nf = mesh.NumberOfFaces();
  auto small = [&](int r) {
    return area[r] < options.MinimumRegionArea ||
      (perimeter[r] > 0.0 && 2.0 * area[r] / perimeter[r] < options.MinimumRegionWidth);
  };
  for (int r = 0; r < count; ++r)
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
  std::vector<char> isSmall(count, 0);
  for (int r : order)
  {
    isSmall[r] = 1;
  }
  for (int f = 0; f < nf; ++f)
  {
    if (isSmall[regions[f]])
    {
      faces[regions[f]].push_back(f);
    }
  }
  return true;
}
}

long long FlowRegions::ChooseJoin(
  const SurfaceMesh& mesh, int s, const std::vector<int>& faces, std::vector<double>& kept) const
{
  std::unordered_map<long long, double> shared; // (neighbour, turn) -> length
  kept.assign(this->N, 0.0);                    // turn -> curve length kept
  for (int f : faces)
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
      if (n == s)
      {
        continue;
      }
      const double length = EdgeLength(mesh, h);
      shared[static_cast<long long>(n) * this->N + this->MotionTurn(mesh, t)] += length;
      if (this->OnCurve[mesh.EdgeOf(h)])
      {
        kept[this->Jump(mesh, t)] += length;
      }
    }
  }
  long long best = -1;
  double bestKept = -1.0, bestLength = 0.0;
  for (const auto& kv : shared)
  {
    const double k = kept[kv.first % this->N];
    if (k > bestKept || (k == bestKept && (kv.second > bestLength ||
                                            (kv.second == bestLength && kv.first < best))))
    {
      best = kv.first;
      bestKept = k;
      bestLength = kv.second;
    }
  }
  return best;
}

bool FlowRegions::MergeSmallRegions(const SurfaceMesh& mesh, const Options& options, bool crowd)
{
  if (this->N == 1 || (options.MinimumRegionArea <= 0.0 && options.MinimumRegionWidth <= 0.0))
  {
    return false;
  }
  // Per small region its faces, smallest first.
  std::vector<int> order;
  std::vector<std::vector<int>> faces(this->RegionCount);
  if (this->RegionArea.empty())
  {
    MeasureRegions(
      mesh, this->Regions, this->RegionCount, nullptr, this->RegionArea, this->RegionPerimeter);
  }
  if (!FindSmallRegions(mesh, this->Regions, this->RegionCount, this->RegionArea,
        this->RegionPerimeter, options, order, faces))
  {
    return false;
  }
  // Each pass joins a small region to a neighbour by turning it so that the
  // motion continues across their boundary: of the turns that do that for
  // some neighbour, the one that keeps the most curve length on the region's
  // boundary (a turn, not the neighbour, decides that), then the neighbour
  // with the longest shared boundary.
  std::vector<char> touched(this->RegionCount, 0), isSmall(touched.size(), 0);
  for (int r : order)
  {
    isSmall[r] = 1;
  }
  std::vector<int> turned;
  bool merged = false;
  for (int s : order)
  {
    if (touched[s])
    {
      continue;
    }
    std::vector<double> kept;
    const long long best = this->ChooseJoin(mesh, s, faces[s], kept);
    if (best < 0 || touched[best / this->N])
    {
      continue;
    }
    const int delta = static_cast<int>(best % this->N);
    for (int f : faces[s])
    {
      this->Turns[f] = Mod(this->Turns[f] - delta, this->N);
    }
    // Its cut edges, where it loses curve length, for the next plan to avoid.
    double curve = 0.0;
    for (int t = 0; t < this->N; ++t)
    {
      curve += t == delta ? 0.0 : kept[t];
    }
    if (curve > 0.0)
    {
      this->MarkPocket(mesh, s, faces[s]);
    }
    // The joined region's part goes with those of the neighbour's faces it
    // now continues from now on (the neighbour may span several parts: its
    // first face's part need not be one it borders, and a turn of the others
    // would split it off again).
    this->JoinContinuedParts(mesh, faces[s], static_cast<int>(best / this->N));
    // The neighbour must not turn later in the pass (a small one could).
    touched[s] = 1;
    touched[best / this->N] = touched[best / this->N] || !crowd || isSmall[best / this->N];
    ++this->MergedCount;
    merged = true;
    turned.push_back(s);
  }
  if (merged)
  {
    this->JoinTurnedRegions(mesh, turned, faces);
  }
  return merged;
}

void FlowRegions::JoinContinuedParts(
  const SurfaceMesh& mesh, const std::vector<int>& faces, int region)
{
  for (int f : faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int h = 3 * f + k;
      if (this->Wanted[h] >= 0 && this->MotionTurn(mesh, h) == 0 &&
        this->Regions[SurfaceMesh::FaceOf(mesh.Twin(h))] == region)
      {
        const int a = this->PartOf(f), b = this->PartOf(SurfaceMesh::FaceOf(mesh.Twin(h)));
        this->PartSets[std::max(a, b)] = std::min(a, b);
      }
    }
  }
}

void FlowRegions::MarkPocket(const SurfaceMesh& mesh, int region, const std::vector<int>& faces)
{
  for (int f : faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int h = 3 * f + k;
      const int t = mesh.Twin(h);
      if (t >= 0 && this->Wanted[t] >= 0 && !this->OnCurve[mesh.EdgeOf(h)] &&
          this->Regions[SurfaceMesh::FaceOf(t)] != region)
      {
        this->Pockets[mesh.EdgeOf(h)] = 1;
      }
    }
  }
}

void FlowRegions::JoinTurnedRegions(const SurfaceMesh& mesh, const std::vector<int>& turned,
  const std::vector<std::vector<int>>& faces)
{
  // A region turned as a whole keeps the motion continuous inside and can
  // only become continuous with its neighbours: the new regions are unions
  // of the old ones, joined across the turned regions' boundary links. Their
  // numbers as FindRegions gives them: the patterned regions in order of
  // their first face (the smallest old number in each union: old numbers
  // follow the first faces too), then the regions of holes alone, in order.
  UnionFind sets(this->RegionCount);
  for (int s : turned)
  {
    for (int f : faces[s])
    {
      for (int k = 0; k < 3; ++k)
      {
        const int h = 3 * f + k;
        if (this->Wanted[h] < 0)
        {
          continue;
        }
        const int r = this->Regions[SurfaceMesh::FaceOf(mesh.Twin(h))];
        if (r != s && this->MotionTurn(mesh, h) == 0)
        {
          sets.Join(s, r);
        }
      }
    }
  }
  std::vector<int> id(this->RegionCount, -1), root(this->RegionCount, -1);
  int count = 0;
  for (int r = 0; r < this->PatternedRegionCount; ++r)
  {
    int& n = root[sets.Find(r)];
    n = n < 0 ? count++ : n;
    id[r] = n;
  }
  const int patterned = count;
  for (int r = this->PatternedRegionCount; r < this->RegionCount; ++r)
  {
    id[r] = count++;
  }
  for (int& r : this->Regions)
  {
    r = id[r];
  }
  // The sizes: those of the regions that joined others measured again (in
  // face order, as a new measure would); the others' kept (a region's
  // perimeter does not change when two other regions join).
  std::vector<double> area(count), perimeter(count);
  std::vector<int> members(count, 0);
  for (int r = 0; r < this->RegionCount; ++r)
  {
    ++members[id[r]];
    area[id[r]] = this->RegionArea[r];
    perimeter[id[r]] = this->RegionPerimeter[r];
  }
  std::vector<char> joined(count, 0);
  for (int r = 0; r < count; ++r)
  {
    joined[r] = members[r] > 1;
  }
  this->RegionArea.swap(area);
  this->RegionPerimeter.swap(perimeter);
  MeasureRegions(mesh, this->Regions, count, &joined, this->RegionArea, this->RegionPerimeter);
  this->RegionCount = count;
  this->PatternedRegionCount = patterned;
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
