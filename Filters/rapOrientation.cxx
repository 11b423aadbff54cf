#include "rapOrientation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <queue>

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
  bool Join(int a, int b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a == b)
    {
      return false;
    }
    this->Parent[std::max(a, b)] = std::min(a, b);
    return true;
  }
};

int CornerOf(const SurfaceMesh& mesh, int f, int v)
{
  const Triangle& t = mesh.Face(f);
  return t[0] == v ? 0 : (t[1] == v ? 1 : 2);
}
}

Vec3 Orientation::Direction(const SurfaceMesh& mesh, int v, int b) const
{
  const Vec3& d = this->Directions[v];
  const double a = b * kTwoPi / this->N;
  return std::cos(a) * d + std::sin(a) * mesh.VertexNormal(v).cross(d);
}


bool Orientation::Compute(const SurfaceMesh& mesh, const std::vector<Vec3>& directions,
  const std::vector<char>& curveEdges, const Options& options, std::string& error)
{
  const int nv = mesh.NumberOfVertices();
  const int nf = mesh.NumberOfFaces();
  const int ne = mesh.NumberOfEdges();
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
  if (!curveEdges.empty() && static_cast<int>(curveEdges.size()) != ne)
  {
    error = "curve edge flags must be one per edge";
    return false;
  }
  this->N = options.Symmetry;
  const int turn = options.BoundaryTurn < 0 ? this->N / 2 : Mod(options.BoundaryTurn, this->N);
  this->Directions.assign(directions.begin(), directions.end());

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

  this->FindRegions(mesh, curveEdges);
  std::vector<BigVector<int>> regionFaces(this->RegionCount);
  {
    std::vector<int> sizes(this->RegionCount, 0);
    for (int f = 0; f < nf; ++f)
    {
      ++sizes[this->Regions[f]];
    }
    for (int r = 0; r < this->RegionCount; ++r)
    {
      regionFaces[r].reserve(sizes[r]);
    }
  }
  for (int f = 0; f < nf; ++f)
  {
    regionFaces[this->Regions[f]].push_back(f);
  }
  this->Corners.assign(3 * nf, 0);
  this->Blocked.assign(ne, 0);
  this->Stamp.assign(nv, -1);
  this->FaceLocal.assign(nf, -1);
  this->VertexLocal.assign(nv, -1);
  for (int r = 0; r < this->RegionCount; ++r)
  {
    this->OrientRegion(mesh, regionFaces[r], r, curveEdges);
  }
  this->TurnRegions(mesh, turn);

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
  this->FindCuts(mesh, curveEdges);
  this->Blocked.clear();
  this->Stamp.clear();
  this->FaceLocal.clear();
  this->VertexLocal.clear();
  return true;
}

bool Orientation::IsRegionBoundary(
  const SurfaceMesh& mesh, int h, const std::vector<char>& curveEdges) const
{
  return mesh.Twin(h) < 0 || (!curveEdges.empty() && curveEdges[mesh.EdgeOf(h)]);
}

void Orientation::FindRegions(const SurfaceMesh& mesh, const std::vector<char>& curveEdges)
{
  const int nf = mesh.NumberOfFaces();
  this->Regions.assign(nf, -1);
  this->RegionCount = 0;
  std::vector<int> stack;
  for (int seed = 0; seed < nf; ++seed)
  {
    if (this->Regions[seed] >= 0)
    {
      continue;
    }
    this->Regions[seed] = this->RegionCount;
    stack.push_back(seed);
    while (!stack.empty())
    {
      const int f = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k)
      {
        const int h = 3 * f + k;
        if (this->IsRegionBoundary(mesh, h, curveEdges))
        {
          continue;
        }
        const int g = SurfaceMesh::FaceOf(mesh.Twin(h));
        if (this->Regions[g] < 0)
        {
          this->Regions[g] = this->RegionCount;
          stack.push_back(g);
        }
      }
    }
    ++this->RegionCount;
  }
}

void Orientation::MarkSteinerCuts(
  const SurfaceMesh& mesh, const BigVector<int>& faces, const std::vector<char>& curveEdges)
{
  // Terminals: each branch face, and the region boundary as one terminal.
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
      onBoundary = onBoundary || this->IsRegionBoundary(mesh, 3 * f + k, curveEdges);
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
      if (this->IsRegionBoundary(mesh, h, curveEdges))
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
      if (this->IsRegionBoundary(mesh, h, curveEdges) || mesh.EdgeHalfEdgeOf(mesh.EdgeOf(h)) != h)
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
    if (!joined.Join(source[b.A], source[b.B]))
    {
      continue;
    }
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

void Orientation::OrientRegion(const SurfaceMesh& mesh, const BigVector<int>& faces,
  int region, const std::vector<char>& curveEdges)
{
  bool anyBranch = false;
  for (int f : faces)
  {
    anyBranch = anyBranch || this->BranchFaces[f];
    for (int k = 0; k < 3; ++k)
    {
      if (this->IsRegionBoundary(mesh, 3 * f + k, curveEdges))
      {
        this->Blocked[mesh.EdgeOf(3 * f + k)] = 1;
      }
    }
  }
  if (anyBranch)
  {
    this->MarkSteinerCuts(mesh, faces, curveEdges);
  }

  // Arcs of the region's edges, from each vertex, as a compact adjacency.
  BigVector<int> vertices;
  vertices.reserve(std::min<size_t>(3 * faces.size(), this->Stamp.size()));
  for (int f : faces)
  {
    for (int v : mesh.Face(f))
    {
      if (this->Stamp[v] != region)
      {
        this->Stamp[v] = region;
        vertices.push_back(v);
      }
    }
  }
  BigVector<int>& local = this->VertexLocal;
  for (size_t a = 0; a < vertices.size(); ++a)
  {
    local[vertices[a]] = static_cast<int>(a);
  }
  struct Arc
  {
    int From, To, Match;
    bool Blocked;
  };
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

  // Breadth first over unblocked arcs; blocked arcs wait until nothing else is left.
  BigVector<int> branch(vertices.size(), -1);
  // First in, first out between head and tail: each vertex enters once.
  BigVector<int> queue(vertices.size());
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
        branch[arc.To] = Mod(branch[a] + arc.Match, this->N);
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
    branch[arc.To] = Mod(branch[arc.From] + arc.Match, this->N);
    queue[tail++] = arc.To;
  }
  for (int f : faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Corners[3 * f + k] = branch[local[mesh.Face(f)[k]]];
    }
  }
}

void Orientation::TurnRegions(const SurfaceMesh& mesh, int turn)
{
  // Votes: at every vertex shared by regions A < B, the turn g_B - g_A that
  // would give B's branch = A's branch + turn there.
  std::map<std::pair<int, int>, std::array<double, 4>> votes;
  std::vector<std::pair<int, int>> seen;
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    seen.clear();
    for (int k = 0; k < mesh.NumberOfFanFaces(v); ++k)
    {
      const int f = mesh.SpokeFace(v, k);
      const std::pair<int, int> rb(this->Regions[f], this->Corners[3 * f + CornerOf(mesh, f, v)]);
      if (std::find(seen.begin(), seen.end(), rb) == seen.end())
      {
        seen.push_back(rb);
      }
    }
    for (size_t a = 0; a < seen.size(); ++a)
    {
      for (size_t b = 0; b < seen.size(); ++b)
      {
        if (seen[a].first < seen[b].first)
        {
          auto& vote = votes[{ seen[a].first, seen[b].first }]; // zero-initialised
          vote[Mod(turn - (seen[b].second - seen[a].second), this->N)] += 1.0;
        }
      }
    }
  }
  std::vector<int> g(this->RegionCount, 0);
  this->Agreement = 1.0;
  if (votes.empty() || this->N == 1)
  {
    return;
  }
  // Connected components of the region graph, solved one by one.
  UnionFind components(this->RegionCount);
  for (const auto& kv : votes)
  {
    components.Join(kv.first.first, kv.first.second);
  }
  std::map<int, std::vector<int>> members;
  for (int r = 0; r < this->RegionCount; ++r)
  {
    members[components.Find(r)].push_back(r);
  }
  auto score = [&](const std::vector<int>& turns) {
    double s = 0.0;
    for (const auto& kv : votes)
    {
      s += kv.second[Mod(turns[kv.first.second] - turns[kv.first.first], this->N)];
    }
    return s;
  };
  for (const auto& kv : members)
  {
    const std::vector<int>& rs = kv.second;
    if (rs.size() < 2)
    {
      continue;
    }
    const double combinations = std::pow(static_cast<double>(this->N), rs.size() - 1.0);
    if (combinations <= 65536.0)
    {
      // Exhaustive: the first region keeps turn 0.
      std::vector<int> best = g;
      double bestScore = -1.0;
      const long long count = static_cast<long long>(combinations);
      for (long long code = 0; code < count; ++code)
      {
        long long c = code;
        for (size_t i = 1; i < rs.size(); ++i)
        {
          g[rs[i]] = static_cast<int>(c % this->N);
          c /= this->N;
        }
        const double s = score(g);
        if (s > bestScore)
        {
          bestScore = s;
          best = g;
        }
      }
      g = best;
    }
    else
    {
      // Local search from all-zero: change one region at a time while it helps.
      double current = score(g);
      bool improved = true;
      for (int pass = 0; improved && pass < 100; ++pass)
      {
        improved = false;
        for (int r : rs)
        {
          for (int t = 0; t < this->N; ++t)
          {
            const int keep = g[r];
            if (t == keep)
            {
              continue;
            }
            g[r] = t;
            const double s = score(g);
            if (s > current + 1e-9)
            {
              current = s;
              improved = true;
            }
            else
            {
              g[r] = keep;
            }
          }
        }
      }
    }
  }
  double total = 0.0, satisfied = 0.0;
  for (const auto& kv : votes)
  {
    total += kv.second[0] + kv.second[1] + kv.second[2] + kv.second[3];
    satisfied += kv.second[Mod(g[kv.first.second] - g[kv.first.first], this->N)];
  }
  this->Agreement = total > 0.0 ? satisfied / total : 1.0;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      int& b = this->Corners[3 * f + k];
      b = Mod(b + g[this->Regions[f]], this->N);
    }
  }
}

void Orientation::FindCuts(const SurfaceMesh& mesh, const std::vector<char>& curveEdges)
{
  this->Cuts.clear();
  this->CutJumps.clear();
  this->CutTotal = 0.0;
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const int h = mesh.EdgeHalfEdgeOf(e);
    if (this->IsRegionBoundary(mesh, h, curveEdges))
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
