#include "rapOrientation.h"

#include "rapMath.h"

#include "rapUnionFind.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <queue>

namespace rap
{

namespace
{
int CornerOf(const SurfaceMesh& mesh, int f, int v)
{
  const Triangle& t = mesh.Face(f);
  return t[0] == v ? 0 : (t[1] == v ? 1 : 2);
}
}

Vec3 Orientation::Direction(const SurfaceMesh& mesh, int v, int b) const
{
  const Vec3& d = this->Directions[v];
  const double a = b * rap::TwoPi / this->N;
  return std::cos(a) * d + std::sin(a) * mesh.VertexNormal(v).cross(d);
}


bool Orientation::Compute(const SurfaceMesh& mesh, const std::vector<Vec3>& directions,
  const Options& options, std::string& error)
{
  const int nv = mesh.NumberOfVertices();
  const int nf = mesh.NumberOfFaces();
  if (options.Symmetry != 1 && options.Symmetry != 2 && options.Symmetry != 4)
  {
    error = "symmetry must be 1, 2 or 4, not " + std::to_string(options.Symmetry);
    return false;
  }
  if (static_cast<int>(directions.size()) != nv)
  {
    error = "one direction per vertex is needed (" + std::to_string(directions.size()) + " for " +
      std::to_string(nv) + " vertices)";
    return false;
  }
  this->N = options.Symmetry;
  this->Directions.assign(directions.begin(), directions.end());

  this->MatchBranches(mesh);
  this->FindComponents(mesh);
  this->OrientComponents(mesh);

  this->VertexBranches.assign(nv, 0);
  for (int v = 0; v < nv; ++v)
  {
    if (mesh.IsUsedVertex(v))
    {
      const int f = mesh.SpokeFace(v, 0);
      this->VertexBranches[v] = this->Corners[3 * f + CornerOf(mesh, f, v)];
    }
  }
  this->OrientedMatchings.resize(3 * nf);
  for (int h = 0; h < 3 * nf; ++h)
  {
    this->OrientedMatchings[h] = Mod(this->VertexBranches[mesh.From(h)] +
        this->HalfEdgeMatchings[h] - this->VertexBranches[mesh.To(h)], this->N);
  }
  this->FindCuts(mesh);
  // The work arrays' storage too (clear would keep it, beside the stripe
  // solve that follows at the peak of memory).
  BigVector<char>().swap(this->Blocked);
  BigVector<int>().swap(this->Stamp);
  BigVector<int>().swap(this->FaceLocal);
  BigVector<int>().swap(this->VertexLocal);
  return true;
}

void Orientation::MatchBranches(const SurfaceMesh& mesh)
{
  const int nv = mesh.NumberOfVertices();
  const int nf = mesh.NumberOfFaces();
  const int ne = mesh.NumberOfEdges();
  // Matchings of the canonical half-edges: the branch at j whose 3D direction
  // is closest to branch 0 at i. Comparing tangent vectors directly (rather
  // than through the frames' transport) keeps a constant field on a plane
  // matched exactly, also at boundary corners where the frames are straightened.
  BigVector<Vec3> branches(static_cast<size_t>(nv) * this->N, Vec3::Zero());
  for (int v = 0; v < nv; ++v)
  {
    for (int b = 0; b < this->N && mesh.IsUsedVertex(v); ++b)
    {
      branches[v * this->N + b] = this->Direction(mesh, v, b);
    }
  }
  this->EdgeMatchings.assign(ne, 0);
  this->HalfEdgeMatchings.assign(3 * nf, 0);
  for (int e = 0; e < ne; ++e)
  {
    const int h = mesh.EdgeHalfEdgeOf(e);
    const Vec3& di = branches[mesh.From(h) * this->N];
    int m = 0;
    double best = -HUGE_VAL;
    for (int b = 0; b < this->N; ++b)
    {
      const double d = di.dot(branches[mesh.To(h) * this->N + b]);
      if (d > best)
      {
        best = d;
        m = b;
      }
    }
    // The twin gets the exact negative, so the pair is antisymmetric.
    this->EdgeMatchings[e] = m;
    this->HalfEdgeMatchings[h] = m;
    if (mesh.Twin(h) >= 0)
    {
      this->HalfEdgeMatchings[mesh.Twin(h)] = Mod(-m, this->N);
    }
  }
  this->BranchFaces.assign(nf, 0);
  this->BranchFaceCount = 0;
  for (int f = 0; f < nf; ++f)
  {
    int sum = 0;
    for (int k = 0; k < 3; ++k)
    {
      sum += this->Matching(3 * f + k);
    }
    if (Mod(sum, this->N) != 0)
    {
      this->BranchFaces[f] = 1;
      ++this->BranchFaceCount;
    }
  }
}

void Orientation::OrientComponents(const SurfaceMesh& mesh)
{
  const int nv = mesh.NumberOfVertices();
  const int nf = mesh.NumberOfFaces();
  const int ne = mesh.NumberOfEdges();
  std::vector<BigVector<int>> componentFaces(this->ComponentCount);
  {
    std::vector<int> sizes(this->ComponentCount, 0);
    for (int f = 0; f < nf; ++f)
    {
      ++sizes[this->Components[f]];
    }
    for (int r = 0; r < this->ComponentCount; ++r)
    {
      componentFaces[r].reserve(sizes[r]);
    }
  }
  for (int f = 0; f < nf; ++f)
  {
    componentFaces[this->Components[f]].push_back(f);
  }
  this->Corners.assign(3 * nf, 0);
  this->Blocked.assign(ne, 0);
  this->Stamp.assign(nv, -1);
  this->FaceLocal.assign(nf, -1);
  this->VertexLocal.assign(nv, -1);
  for (int r = 0; r < this->ComponentCount; ++r)
  {
    this->OrientComponent(mesh, componentFaces[r], r);
  }
}

void Orientation::FindComponents(const SurfaceMesh& mesh)
{
  std::vector<int> components;
  this->ComponentCount = mesh.FaceComponents(components);
  this->Components.assign(components.begin(), components.end());
}

// Long by design: Mehlhorn's Steiner-tree approximation in its steps
// (terminals, multi-source Dijkstra on the dual graph, bridges in Kruskal
// order, the paths behind the chosen bridges) over the same per-face tables.
void Orientation::MarkSteinerCuts(const SurfaceMesh& mesh, const BigVector<int>& faces)
{
  // Terminals: each branch face, and the mesh boundary as one terminal.
  // Multi-source Dijkstra on the dual graph gives every face its nearest
  // terminal; the cheapest dual edges between the terminals' cells, taken in
  // Kruskal order, join all terminals (Mehlhorn's 2-approximation of the
  // Steiner tree). The chosen edges and the shortest paths behind them are the
  // cut candidates.
  BigVector<int>& local = this->FaceLocal;
  for (size_t a = 0; a < faces.size(); ++a)
  {
    local[faces[a]] = static_cast<int>(a);
  }
  const int n = static_cast<int>(faces.size());
  BigVector<double> dist(n, HUGE_VAL);
  BigVector<int> source(n, -1);
  BigVector<int> parentEdge(n, -1);
  BigVector<Vec3> centre(n);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  int terminals = 1; // terminal 0 is the boundary
  std::vector<int> boundaryTerminals;
  for (int a = 0; a < n; ++a)
  {
    const int f = faces[a];
    const Triangle& t = mesh.Face(f);
    centre[a] = (mesh.Point(t[0]) + mesh.Point(t[1]) + mesh.Point(t[2])) / 3.0;
    bool onBoundary = false;
    for (int k = 0; k < 3; ++k)
    {
      onBoundary = onBoundary || mesh.Twin(3 * f + k) < 0;
    }
    if (this->BranchFaces[f])
    {
      source[a] = terminals++;
      if (onBoundary)
      {
        boundaryTerminals.push_back(source[a]);
      }
    }
    else if (onBoundary)
    {
      source[a] = 0;
    }
    if (source[a] >= 0)
    {
      dist[a] = 0.0;
      heap.emplace(0.0, a);
    }
  }
  while (!heap.empty())
  {
    const Item top = heap.top();
    heap.pop();
    const int a = top.second;
    if (top.first > dist[a])
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const int h = 3 * faces[a] + k;
      if (mesh.Twin(h) < 0)
      {
        continue;
      }
      const int b = local[SurfaceMesh::FaceOf(mesh.Twin(h))];
      const double d = dist[a] + (centre[b] - centre[a]).norm();
      if (d < dist[b])
      {
        dist[b] = d;
        source[b] = source[a];
        parentEdge[b] = mesh.EdgeOf(h);
        heap.emplace(d, b);
      }
    }
  }
  struct Bridge
  {
    double Cost;
    int Edge, A, B;
    bool operator<(const Bridge& o) const
    {
      return this->Cost < o.Cost || (this->Cost == o.Cost && this->Edge < o.Edge);
    }
  };
  std::vector<Bridge> bridges;
  for (int a = 0; a < n; ++a)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int h = 3 * faces[a] + k;
      if (mesh.Twin(h) < 0 || mesh.EdgeHalfEdgeOf(mesh.EdgeOf(h)) != h)
      {
        continue;
      }
      const int b = local[SurfaceMesh::FaceOf(mesh.Twin(h))];
      if (source[a] >= 0 && source[b] >= 0 && source[a] != source[b])
      {
        bridges.push_back(
          { dist[a] + (centre[b] - centre[a]).norm() + dist[b], mesh.EdgeOf(h), a, b });
      }
    }
  }
  std::sort(bridges.begin(), bridges.end());
  UnionFind joined(terminals);
  for (int t : boundaryTerminals)
  {
    joined.Join(0, t); // a branch face on the boundary can send its cut out at once
  }
  for (const Bridge& b : bridges)
  {
    if (joined.Find(source[b.A]) == joined.Find(source[b.B]))
    {
      continue;
    }
    joined.Join(source[b.A], source[b.B]);
    this->Blocked[b.Edge] = 1;
    for (int a : { b.A, b.B })
    {
      while (parentEdge[a] >= 0)
      {
        const int e = parentEdge[a];
        this->Blocked[e] = 1;
        const int h = mesh.EdgeHalfEdgeOf(e);
        const int f = SurfaceMesh::FaceOf(h) == faces[a] ? SurfaceMesh::FaceOf(mesh.Twin(h))
                                                          : SurfaceMesh::FaceOf(h);
        a = local[f];
      }
    }
  }
}

namespace
{
// An arc of a component's edge from vertex From to To (local numbers), the
// branch matching along it, and whether it crosses a cut.
struct Arc
{
  int From, To, Match;
  bool Blocked;
};

// Each vertex's branch (start: the arcs' rows per vertex), breadth first
// from vertex 0 over unblocked arcs; blocked arcs wait until nothing else is
// left.
BigVector<int> SpreadBranches(const BigVector<int>& start, const BigVector<Arc>& arcs, int n)
{
  BigVector<int> branch(start.size() - 1, -1);
  // First in, first out between head and tail: each vertex enters once.
  BigVector<int> queue(start.size() - 1);
  size_t head = 0, tail = 0;
  std::vector<int> deferred;
  branch[0] = 0;
  queue[tail++] = 0;
  size_t next = 0;
  while (true)
  {
    while (head < tail)
    {
      const int a = queue[head++];
      for (int k = start[a]; k < start[a + 1]; ++k)
      {
        const Arc& arc = arcs[k];
        if (branch[arc.To] >= 0)
        {
          continue;
        }
        if (arc.Blocked)
        {
          deferred.push_back(k);
          continue;
        }
        branch[arc.To] = Mod(branch[a] + arc.Match, n);
        queue[tail++] = arc.To;
      }
    }
    while (next < deferred.size() && branch[arcs[deferred[next]].To] >= 0)
    {
      ++next;
    }
    if (next == deferred.size())
    {
      break;
    }
    const Arc& arc = arcs[deferred[next]];
    branch[arc.To] = Mod(branch[arc.From] + arc.Match, n);
    queue[tail++] = arc.To;
  }
  return branch;
}
}

void Orientation::OrientComponent(
  const SurfaceMesh& mesh, const BigVector<int>& faces, int component)
{
  bool anyBranch = false;
  for (int f : faces)
  {
    anyBranch = anyBranch || this->BranchFaces[f];
    for (int k = 0; k < 3; ++k)
    {
      if (mesh.Twin(3 * f + k) < 0)
      {
        this->Blocked[mesh.EdgeOf(3 * f + k)] = 1;
      }
    }
  }
  if (anyBranch)
  {
    this->MarkSteinerCuts(mesh, faces);
  }

  // Arcs of the component's edges, from each vertex, as a compact adjacency.
  BigVector<int> vertices;
  vertices.reserve(std::min<size_t>(3 * faces.size(), this->Stamp.size()));
  for (int f : faces)
  {
    for (int v : mesh.Face(f))
    {
      if (this->Stamp[v] != component)
      {
        this->Stamp[v] = component;
        vertices.push_back(v);
      }
    }
  }
  BigVector<int>& local = this->VertexLocal;
  for (size_t a = 0; a < vertices.size(); ++a)
  {
    local[vertices[a]] = static_cast<int>(a);
  }
  // Grouped by From in the order they are met (a stable counting sort).
  BigVector<int> start(vertices.size() + 1, 0);
  for (int f : faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++start[local[mesh.From(3 * f + k)] + 1];
      ++start[local[mesh.To(3 * f + k)] + 1];
    }
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  BigVector<Arc> arcs(static_cast<size_t>(start.back()));
  {
    BigVector<int> fill(start.begin(), start.end() - 1);
    for (int f : faces)
    {
      for (int k = 0; k < 3; ++k)
      {
        const int h = 3 * f + k;
        const int e = mesh.EdgeOf(h);
        const int i = local[mesh.From(h)], j = local[mesh.To(h)];
        const int m = this->Matching(h);
        const bool blocked = this->Blocked[e] != 0;
        arcs[fill[i]++] = { i, j, m, blocked };
        arcs[fill[j]++] = { j, i, Mod(-m, this->N), blocked };
      }
    }
  }

  const BigVector<int> branch = SpreadBranches(start, arcs, this->N);
  for (int f : faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Corners[3 * f + k] = branch[local[mesh.Face(f)[k]]];
    }
  }
}

void Orientation::FindCuts(const SurfaceMesh& mesh)
{
  this->Cuts.clear();
  this->CutJumps.clear();
  this->CutTotal = 0.0;
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const int h = mesh.EdgeHalfEdgeOf(e);
    if (mesh.Twin(h) < 0)
    {
      continue;
    }
    const int f = SurfaceMesh::FaceOf(h);
    const int bi = this->Corners[3 * f + h % 3];
    const int bj = this->Corners[3 * f + (h % 3 + 1) % 3];
    const int jump = Mod(bj - bi - this->EdgeMatchings[e], this->N);
    if (jump != 0)
    {
      this->Cuts.push_back(e);
      this->CutJumps.push_back(jump);
      // The cut runs through the two faces: measure it between their centres.
      const Triangle& a = mesh.Face(f);
      const Triangle& b = mesh.Face(SurfaceMesh::FaceOf(mesh.Twin(h)));
      this->CutTotal += ((mesh.Point(a[0]) + mesh.Point(a[1]) + mesh.Point(a[2])) -
                          (mesh.Point(b[0]) + mesh.Point(b[1]) + mesh.Point(b[2])))
                          .norm() /
        3.0;
    }
  }
}

} // namespace rap
