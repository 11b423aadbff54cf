#include "rapCurveSnap.h"

#include <Eigen/Core>

#include <algorithm>
#include <numeric>
#include <queue>
#include <sstream>
#include <unordered_map>

namespace rap
{

/**
 * A bounding-volume hierarchy over items with boxes: median splits of the
 * items' centres along the longest axis, at most four items per leaf, nodes
 * in depth-first order (a node's first child follows it).
 */
class CurveSnap::Hierarchy
{
public:
  /** box(item, lo, hi) gives an item's box; items are the ids to index. */
  template <class Box>
  void Build(std::vector<int> items, const Box& box)
  {
    this->Items = std::move(items);
    const int n = static_cast<int>(this->Items.size());
    std::vector<Eigen::Vector3f> centres(n);
    int largest = 0;
    for (int k = 0; k < n; ++k)
    {
      Vec3 lo, hi;
      box(this->Items[k], lo, hi);
      centres[k] = (0.5 * (lo + hi)).cast<float>();
      largest = std::max(largest, this->Items[k]);
    }
    // Centres by item id for the splits (the items move, their ids stay).
    this->Centre.assign(static_cast<size_t>(largest) + 1, Eigen::Vector3f::Zero());
    for (int k = 0; k < n; ++k)
    {
      this->Centre[this->Items[k]] = centres[k];
    }
    std::vector<Eigen::Vector3f>().swap(centres);
    this->Nodes.clear();
    this->Nodes.reserve(static_cast<size_t>(n / 2 + 2));
    if (n > 0)
    {
      this->BuildNode(0, n, box);
    }
    std::vector<Eigen::Vector3f>().swap(this->Centre);
  }

  /**
   * Calls visit(item) for the items of every leaf whose box is within
   * sqrt(radius2) of x, nearer nodes first; visit may shrink radius2.
   */
  template <class Visit>
  void Search(const Vec3& x, double& radius2, const Visit& visit) const
  {
    if (this->Nodes.empty())
    {
      return;
    }
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0)
    {
      const Node& node = this->Nodes[stack[--top]];
      if (Distance2(x, node) > radius2)
      {
        continue;
      }
      if (node.Count > 0)
      {
        for (int k = node.First; k < node.First + node.Count; ++k)
        {
          visit(this->Items[k]);
        }
        continue;
      }
      const int near = static_cast<int>(&node - this->Nodes.data()) + 1, far = node.First;
      const bool swap = Distance2(x, this->Nodes[far]) < Distance2(x, this->Nodes[near]);
      // The nearer child is popped first.
      stack[top++] = swap ? near : far;
      stack[top++] = swap ? far : near;
    }
  }

private:
  struct Node
  {
    Vec3 Lo, Hi;
    int First; // leaf: first of Count items; inner: the second child
    int Count; // 0 for inner nodes
  };

  static double Distance2(const Vec3& x, const Node& node)
  {
    return (node.Lo - x).cwiseMax(x - node.Hi).cwiseMax(0.0).squaredNorm();
  }

  template <class Box>
  int BuildNode(int begin, int end, const Box& box)
  {
    const int index = static_cast<int>(this->Nodes.size());
    this->Nodes.push_back({ Vec3::Zero(), Vec3::Zero(), begin, end - begin });
    if (end - begin <= 4)
    {
      Vec3 lo = Vec3::Constant(HUGE_VAL), hi = Vec3::Constant(-HUGE_VAL);
      for (int k = begin; k < end; ++k)
      {
        Vec3 a, b;
        box(this->Items[k], a, b);
        lo = lo.cwiseMin(a);
        hi = hi.cwiseMax(b);
      }
      this->Nodes[index].Lo = lo;
      this->Nodes[index].Hi = hi;
      return index;
    }
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(HUGE_VALF);
    Eigen::Vector3f hi = Eigen::Vector3f::Constant(-HUGE_VALF);
    for (int k = begin; k < end; ++k)
    {
      lo = lo.cwiseMin(this->Centre[this->Items[k]]);
      hi = hi.cwiseMax(this->Centre[this->Items[k]]);
    }
    int axis;
    (hi - lo).maxCoeff(&axis);
    const int middle = begin + (end - begin) / 2;
    std::nth_element(this->Items.begin() + begin, this->Items.begin() + middle,
      this->Items.begin() + end, [this, axis](int a, int b) {
        const float ca = this->Centre[a][axis], cb = this->Centre[b][axis];
        return ca < cb || (ca == cb && a < b);
      });
    this->BuildNode(begin, middle, box);
    const int second = this->BuildNode(middle, end, box);
    Node& node = this->Nodes[index];
    const Node& left = this->Nodes[index + 1];
    const Node& right = this->Nodes[second];
    node.Lo = left.Lo.cwiseMin(right.Lo);
    node.Hi = left.Hi.cwiseMax(right.Hi);
    node.First = second;
    node.Count = 0;
    return index;
  }

  std::vector<Node> Nodes;
  std::vector<int> Items;
  std::vector<Eigen::Vector3f> Centre; // during Build only
};

Vec3 ClosestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return a;
  }
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    return a + (d1 / (d1 - d3)) * ab;
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    return a + (d2 / (d2 - d6)) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const double denominator = 1.0 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

CurveSnap::CurveSnap(const SurfaceMesh& mesh)
  : Mesh(mesh)
  , HalfEdge(0.5 * mesh.MeanEdgeLength())
{
}

CurveSnap::~CurveSnap() = default;

void CurveSnap::BuildFaceIndex() const
{
  if (this->Faces)
  {
    return;
  }
  const SurfaceMesh& mesh = this->Mesh;
  std::vector<int> faces(mesh.NumberOfFaces());
  std::iota(faces.begin(), faces.end(), 0);
  this->Faces.reset(new Hierarchy);
  this->Faces->Build(std::move(faces), [&mesh](int f, Vec3& lo, Vec3& hi) {
    const Triangle& t = mesh.Face(f);
    lo = mesh.Point(t[0]).cwiseMin(mesh.Point(t[1])).cwiseMin(mesh.Point(t[2]));
    hi = mesh.Point(t[0]).cwiseMax(mesh.Point(t[1])).cwiseMax(mesh.Point(t[2]));
  });
}

void CurveSnap::BuildVertexIndex() const
{
  if (this->Vertices)
  {
    return;
  }
  const SurfaceMesh& mesh = this->Mesh;
  std::vector<int> vertices;
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    if (mesh.IsUsedVertex(v))
    {
      vertices.push_back(v);
    }
  }
  this->Vertices.reset(new Hierarchy);
  this->Vertices->Build(std::move(vertices), [&mesh](int v, Vec3& lo, Vec3& hi) {
    lo = hi = mesh.Point(v);
  });
}

double CurveSnap::FaceDistance(const Vec3& x, int face) const
{
  const Triangle& t = this->Mesh.Face(face);
  const SurfaceMesh& m = this->Mesh;
  return (ClosestOnTriangle(x, m.Point(t[0]), m.Point(t[1]), m.Point(t[2])) - x).norm();
}

CurveSnap::SurfacePoint CurveSnap::Nearest(const Vec3& x, double maxDistance) const
{
  this->BuildFaceIndex();
  SurfacePoint best;
  double radius2 = maxDistance < HUGE_VAL ? maxDistance * maxDistance : HUGE_VAL;
  this->Faces->Search(x, radius2, [&](int f) {
    const double d = this->FaceDistance(x, f);
    if (d <= maxDistance && (d < best.Distance || (d == best.Distance && f < best.Face)))
    {
      best.Face = f;
      best.Distance = d;
      radius2 = std::min(radius2, d * d);
    }
  });
  return best;
}

int CurveSnap::ChooseCorner(
  const Vec3& x, const std::vector<std::pair<int, double>>& faces, double& distance) const
{
  // The candidates: faces within the slack of the nearest one.
  const double slack = this->Slack(distance);
  double nearest = HUGE_VAL;
  for (const auto& face : faces)
  {
    if (face.second <= distance + slack)
    {
      for (int v : this->Mesh.Face(face.first))
      {
        nearest = std::min(nearest, (this->Mesh.Point(v) - x).norm());
      }
    }
  }
  // Their nearest corner, near-ties to the smaller id.
  int best = -1;
  for (const auto& face : faces)
  {
    if (face.second <= distance + slack)
    {
      for (int v : this->Mesh.Face(face.first))
      {
        if ((best < 0 || v < best) && (this->Mesh.Point(v) - x).norm() <= nearest + slack)
        {
          best = v;
        }
      }
    }
  }
  return best;
}

int CurveSnap::NearestCorner(const Vec3& x, double& distance, double maxDistance) const
{
  const SurfacePoint nearest = this->Nearest(x, maxDistance);
  distance = nearest.Distance;
  if (nearest.Face < 0)
  {
    return -1;
  }
  const double reach = distance + this->Slack(distance);
  std::vector<std::pair<int, double>> faces;
  double radius2 = reach * reach;
  this->Faces->Search(x, radius2, [&](int f) {
    const double d = this->FaceDistance(x, f);
    if (d <= reach)
    {
      faces.emplace_back(f, d);
    }
  });
  return this->ChooseCorner(x, faces, distance);
}

namespace
{
// The faces that share a corner with face f (f among them), each once.
void CollectFacesAround(const SurfaceMesh& mesh, int f, std::vector<int>& faces)
{
  faces.clear();
  for (int v : mesh.Face(f))
  {
    for (int k = 0; k < mesh.NumberOfFanFaces(v); ++k)
    {
      const int g = mesh.SpokeFace(v, k);
      if (std::find(faces.begin(), faces.end(), g) == faces.end())
      {
        faces.push_back(g);
      }
    }
  }
}
}

void CurveSnap::FacesAround(int face, std::vector<int>& faces) const
{
  CollectFacesAround(this->Mesh, face, faces);
}

int CurveSnap::NearestCornerOnFace(const Vec3& x, int face, double& distance) const
{
  std::vector<int> around;
  CollectFacesAround(this->Mesh, face, around);
  return this->NearestCornerAmong(x, around, distance);
}

int CurveSnap::NearestCornerAmong(const Vec3& x,
  const std::vector<int>& around,
  double& distance) const
{
  std::vector<std::pair<int, double>> faces;
  faces.reserve(around.size());
  distance = HUGE_VAL;
  const SurfaceMesh& mesh = this->Mesh;
  for (int f : around)
  {
    // The distance from the face's plane is a lower bound of that from the
    // face: a face beyond the nearest one's slack by it cannot be a
    // candidate of ChooseCorner (the bound only falls as faces come). Not
    // for near-degenerate faces, whose normals rounding turns; a margin of
    // 1e-6 half edges covers the others' rounding.
    if (mesh.FaceArea(f) > 1e-6 * this->HalfEdge * this->HalfEdge)
    {
      const double plane = std::abs(mesh.FaceNormal(f).dot(x - mesh.Point(mesh.Face(f)[0])));
      if (plane > distance + this->Slack(distance) + 1e-6 * this->HalfEdge)
      {
        continue;
      }
    }
    faces.emplace_back(f, this->FaceDistance(x, f));
    distance = std::min(distance, faces.back().second);
  }
  return this->ChooseCorner(x, faces, distance);
}

double CurveSnap::DistanceAroundFace(const Vec3& x, int face) const
{
  std::vector<int> around;
  CollectFacesAround(this->Mesh, face, around);
  double distance = HUGE_VAL;
  for (int f : around)
  {
    distance = std::min(distance, this->FaceDistance(x, f));
  }
  return distance;
}

int CurveSnap::NearestVertex(const Vec3& x) const
{
  int best = -1;
  double best2 = HUGE_VAL;
  auto consider = [&](int v) {
    const double d2 = (this->Mesh.Point(v) - x).squaredNorm();
    if (d2 < best2 || (d2 == best2 && v < best))
    {
      best = v;
      best2 = d2;
    }
  };
  this->BuildVertexIndex();
  double radius2 = best2;
  this->Vertices->Search(x, radius2, [&](int v) {
    consider(v);
    radius2 = best2;
  });
  return best;
}

int CurveSnap::LocationFace(const MeshLocation& location) const
{
  const SurfaceMesh& mesh = this->Mesh;
  if (!location.IsKnown() || location.A >= mesh.NumberOfVertices() ||
    location.B >= mesh.NumberOfVertices() || location.B < 0 || !mesh.IsUsedVertex(location.A))
  {
    return -1;
  }
  if (location.A == location.B)
  {
    return mesh.NumberOfFanFaces(location.A) > 0 ? mesh.SpokeFace(location.A, 0) : -1;
  }
  int h = mesh.FindHalfEdge(location.A, location.B);
  h = h >= 0 ? h : mesh.FindHalfEdge(location.B, location.A);
  return h >= 0 ? SurfaceMesh::FaceOf(h) : -1;
}

int CurveSnap::SegmentFace(const MeshLocation& a, const MeshLocation& b) const
{
  if (this->LocationFace(a) < 0 || this->LocationFace(b) < 0)
  {
    return -1;
  }
  int corners[4];
  int count = 0;
  for (int v : { a.A, a.B, b.A, b.B })
  {
    if (std::find(corners, corners + count, v) == corners + count)
    {
      corners[count++] = v;
    }
  }
  if (count > 3)
  {
    return -1;
  }
  const SurfaceMesh& mesh = this->Mesh;
  for (int k = 0; k < mesh.NumberOfFanFaces(a.A); ++k)
  {
    const int f = mesh.SpokeFace(a.A, k);
    const Triangle& t = mesh.Face(f);
    bool all = true;
    for (int c = 0; c < count && all; ++c)
    {
      all = std::find(t.begin(), t.end(), corners[c]) != t.end();
    }
    if (all)
    {
      return f;
    }
  }
  return -1;
}

Vec3 CurveSnap::LocationPoint(const MeshLocation& location) const
{
  return (1.0 - location.Weight) * this->Mesh.Point(location.A) +
    location.Weight * this->Mesh.Point(location.B);
}

int CurveSnap::NearestVertexAroundFace(const Vec3& x, int face) const
{
  std::vector<int> around;
  CollectFacesAround(this->Mesh, face, around);
  int best = -1;
  double best2 = HUGE_VAL;
  for (int f : around)
  {
    for (int v : this->Mesh.Face(f))
    {
      const double d2 = (this->Mesh.Point(v) - x).squaredNorm();
      if (d2 < best2 || (d2 == best2 && v < best))
      {
        best = v;
        best2 = d2;
      }
    }
  }
  return best;
}

namespace
{
// Short loops a walk drops (see CurveEdges).
constexpr int kShortLoop = 8;
}

std::string CurveTooFar(double distance, double share, double diagonal)
{
  std::ostringstream text;
  text << distance << " from the surface, farther than the tolerance " << share * diagonal
       << " (CurveTolerance " << share << " of the bounding-box diagonal)";
  return text.str();
}

CurveEdges::CurveEdges(const CurveSnap& snap, std::vector<char> blocked, double curveTolerance)
  : Snapper(snap)
  , Mesh(snap.GetMesh())
  , Blocked(std::move(blocked))
  , Share(curveTolerance)
  , Tolerance(curveTolerance * snap.GetMesh().BoundsDiagonal())
  , Edges(snap.GetMesh().NumberOfEdges(), 0)
  , Position(snap.GetMesh().NumberOfVertices(), -1)
{
  this->Blocked.resize(this->Mesh.NumberOfEdges(), 0);
}

int CurveEdges::Snap(const Vec3& x, int face, std::string& error) const
{
  const SurfaceMesh& mesh = this->Mesh;
  const int vertex = face >= 0 ? this->Snapper.NearestVertexAroundFace(x, face)
                               : this->Snapper.NearestVertex(x);
  double distance = HUGE_VAL;
  if (face >= 0)
  {
    distance = this->Snapper.DistanceAroundFace(x, face);
  }
  else if (vertex >= 0)
  {
    // The nearest surface point lies on a face around the nearest vertex or,
    // on coarse or sharp meshes, around one of its neighbours.
    auto fanDistance = [&](int v) {
      for (int k = 0; k < mesh.NumberOfFanFaces(v); ++k)
      {
        const Triangle& t = mesh.Face(mesh.SpokeFace(v, k));
        distance = std::min(distance,
          (ClosestOnTriangle(x, mesh.Point(t[0]), mesh.Point(t[1]), mesh.Point(t[2])) - x).norm());
      }
    };
    fanDistance(vertex);
    for (int k = 0; k < mesh.NumberOfSpokes(vertex) && distance > this->Tolerance; ++k)
    {
      fanDistance(mesh.Spoke(vertex, k));
    }
  }
  if (vertex < 0 || distance > this->Tolerance)
  {
    std::ostringstream text;
    text << "a salient-curve point (" << x.x() << ", " << x.y() << ", " << x.z() << ") is ";
    if (vertex < 0)
    {
      text << "not near the surface (CurveTolerance " << this->Share
           << " of the bounding-box diagonal, " << this->Tolerance << ")";
    }
    else
    {
      text << CurveTooFar(distance, this->Share, this->Mesh.BoundsDiagonal());
    }
    error = text.str();
    return -1;
  }
  return vertex;
}

bool CurveEdges::Join(int a, int b, std::vector<int>& path) const
{
  const SurfaceMesh& mesh = this->Mesh;
  const double limit = 4.0 * (mesh.Point(a) - mesh.Point(b)).norm() + 4.0 * mesh.MeanEdgeLength();
  std::unordered_map<int, double> dist{ { a, 0.0 } };
  std::unordered_map<int, int> via;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  heap.emplace(0.0, a);
  while (!heap.empty())
  {
    const Item top = heap.top();
    heap.pop();
    if (top.second == b)
    {
      break;
    }
    if (top.first > dist[top.second] || top.first > limit)
    {
      continue;
    }
    const int i = top.second;
    for (int k = 0; k < mesh.NumberOfSpokes(i); ++k)
    {
      const int j = mesh.Spoke(i, k);
      int h = mesh.FindHalfEdge(i, j);
      h = h >= 0 ? h : mesh.FindHalfEdge(j, i);
      if (h < 0 || this->Blocked[mesh.EdgeOf(h)])
      {
        continue;
      }
      const double d = top.first + (mesh.Point(j) - mesh.Point(i)).norm();
      auto it = dist.find(j);
      if (it == dist.end() || d < it->second)
      {
        dist[j] = d;
        via[j] = i;
        heap.emplace(d, j);
      }
    }
  }
  if (!via.count(b))
  {
    return false;
  }
  path.clear();
  for (int v = b; v != a; v = via[v])
  {
    path.push_back(v);
  }
  std::reverse(path.begin(), path.end());
  return true;
}

void CurveEdges::Step(int v)
{
  const int at = this->Position[v];
  if (at >= 0 && static_cast<int>(this->Walk.size()) - at <= kShortLoop)
  {
    for (size_t k = at + 1; k < this->Walk.size(); ++k)
    {
      this->Position[this->Walk[k]] = -1;
    }
    this->Walk.resize(at + 1);
    return;
  }
  this->Position[v] = static_cast<int>(this->Walk.size());
  this->Walk.push_back(v);
}

void CurveEdges::Finish()
{
  const SurfaceMesh& mesh = this->Mesh;
  for (size_t k = 0; k + 1 < this->Walk.size(); ++k)
  {
    int h = mesh.FindHalfEdge(this->Walk[k], this->Walk[k + 1]);
    const bool along = h >= 0;
    h = along ? h : mesh.FindHalfEdge(this->Walk[k + 1], this->Walk[k]);
    const int e = mesh.EdgeOf(h);
    // +1 where the curve runs along the edge's own half-edge.
    this->Edges[e] = static_cast<signed char>((mesh.EdgeHalfEdgeOf(e) == h) == along ? 1 : -1);
  }
  for (int v : this->Walk)
  {
    this->Position[v] = -1;
  }
  this->Walk.clear();
}

bool CurveEdges::AddPolyline(
  const std::vector<Vec3>& points, const std::vector<MeshLocation>& locations, std::string& error)
{
  auto location = [&locations](size_t k) {
    return k < locations.size() ? locations[k] : MeshLocation();
  };
  const double spacing = 0.5 * this->Mesh.MeanEdgeLength();
  std::vector<int> path;
  this->Walk.clear();
  for (size_t k = 0; k < points.size(); ++k)
  {
    const Vec3& p = points[k];
    const Vec3& from = k > 0 ? points[k - 1] : p;
    const int samples =
      k == 0 ? 1 : std::max(1, static_cast<int>(std::ceil((p - from).norm() / spacing)));
    // The face that holds the samples, where the curve says.
    const int segment = k == 0 ? -1 : this->Snapper.SegmentFace(location(k - 1), location(k));
    const int end = segment >= 0 ? segment : this->Snapper.LocationFace(location(k));
    for (int s = 1; s <= samples; ++s)
    {
      const Vec3 x = k == 0 ? p : Vec3(from + (p - from) * (double(s) / samples));
      const int v = this->Snap(x, s == samples ? end : segment, error);
      if (v < 0)
      {
        for (int w : this->Walk)
        {
          this->Position[w] = -1;
        }
        this->Walk.clear();
        return false;
      }
      if (this->Walk.empty())
      {
        this->Step(v);
        continue;
      }
      if (v == this->Walk.back())
      {
        continue;
      }
      if (!this->Join(this->Walk.back(), v, path))
      {
        // Split the curve here and go on from v.
        this->Finish();
        ++this->Gaps;
        this->Step(v);
        continue;
      }
      for (int w : path)
      {
        // A closed curve's walk may return to its first vertex.
        if (w == this->Walk.front() && this->Walk.size() > static_cast<size_t>(kShortLoop))
        {
          this->Walk.push_back(w);
          this->Position[w] = -1;
          continue;
        }
        this->Step(w);
      }
    }
  }
  this->Finish();
  return true;
}

} // namespace rap
