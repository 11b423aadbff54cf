#include "rapCrestLines.h"

#include "rapMath.h"

#include <algorithm>
#include <cmath>

namespace rap
{

void CrestLines::Extract(const SurfaceMesh& mesh, const CurvatureField* field,
  const Options& options, const SurfaceMesh* crestGeometry)
{
  const SurfaceMesh& crestMesh = crestGeometry ? *crestGeometry : mesh;
  this->OutPoints.clear();
  this->OutLocations.clear();
  this->OutTangents.clear();
  this->OutLines.clear();
  std::vector<char> featureVertex(mesh.NumberOfVertices(), 0);
  if (options.FeatureEdges)
  {
    this->ExtractFeatureEdges(mesh, options.FeatureAngle * rap::Pi / 180.0, featureVertex);
  }
  if (field && field->Size() == mesh.NumberOfVertices() &&
    crestMesh.NumberOfVertices() == mesh.NumberOfVertices() &&
    crestMesh.NumberOfFaces() == mesh.NumberOfFaces())
  {
    if (options.Ridges)
    {
      this->ExtractCrests(crestMesh, *field, Ridge, featureVertex);
    }
    if (options.Valleys)
    {
      this->ExtractCrests(crestMesh, *field, Valley, featureVertex);
    }
  }
  if (crestGeometry)
  {
    this->PlaceOn(mesh);
  }
  this->Finish(options);
}

void CrestLines::PlaceOn(const SurfaceMesh& mesh)
{
  for (size_t i = 0; i < this->OutPoints.size(); ++i)
  {
    const Location& where = this->OutLocations[i];
    this->OutPoints[i] =
      (1.0 - where.Weight) * mesh.Point(where.A) + where.Weight * mesh.Point(where.B);
  }
  for (Line& line : this->OutLines)
  {
    line.Length = 0.0;
    const std::vector<int>& ids = line.PointIds;
    for (size_t i = 1; i < ids.size(); ++i)
    {
      line.Length += (this->OutPoints[ids[i]] - this->OutPoints[ids[i - 1]]).norm();
    }
  }
}

// Long by design: its two steps (zero crossings on the edges, then the
// triangles joining them) share the crest's curvature, direction and
// derivative rules (the lambdas) and the node tables of step 1.
void CrestLines::ExtractCrests(const SurfaceMesh& mesh, const CurvatureField& field,
  LineType type, const std::vector<char>& skipVertex)
{
  const bool ridge = type == Ridge;
  const std::vector<double>& k = ridge ? field.MaxCurvature : field.MinCurvature;
  const std::vector<double>& other = ridge ? field.MinCurvature : field.MaxCurvature;
  const std::vector<Vec3>& t = ridge ? field.MaxDirection : field.MinDirection;
  const std::vector<double>& e = ridge ? field.MaxDerivative : field.MinDerivative;
  // Ridges need k_max > |k_min|, valleys k_min < -|k_max|: the crest's
  // curvature dominates. Flat vertices (both zero) are neither.
  auto regular = [&](int v) {
    return !skipVertex[v] && (ridge ? k[v] > std::abs(other[v]) : k[v] < -std::abs(other[v]));
  };
  // Derivatives at round-off level are zero, and a zero counts as positive
  // along the vertex's own direction: where a crest runs exactly through
  // vertices (symmetric meshes) their derivatives are noise, and this
  // tie-break makes every edge around such a vertex agree.
  const double scale = 1e-9 / mesh.MeanEdgeLength();
  auto derivative = [&](int v) {
    const double tiny = scale * std::max(std::abs(k[v]), std::abs(other[v]));
    return std::abs(e[v]) > tiny ? e[v] : 0.0;
  };
  auto sign = [](double x) { return x < 0.0 ? -1.0 : 1.0; };

  // 1. Zero crossings of e on the edges, t(b) oriented like t(a) (e(b) flips
  // with it). Crossings exactly at a vertex share one node.
  std::vector<Node> nodes;
  std::vector<double> nodeCurvature;
  // An edge between two crest vertices (both derivatives zero) whose
  // directions disagree holds both vertex nodes: which one a triangle needs
  // depends on its third vertex.
  std::vector<int> nodeOfEdge(mesh.NumberOfEdges(), -1);
  std::vector<int> secondNodeOfEdge(mesh.NumberOfEdges(), -1);
  std::vector<int> nodeOfVertex(mesh.NumberOfVertices(), -1);
  auto vertexNode = [&](int v) {
    if (nodeOfVertex[v] < 0)
    {
      nodeOfVertex[v] = static_cast<int>(nodes.size());
      nodes.push_back({ mesh.Point(v), { v, v, 0.0 } });
      nodeCurvature.push_back(k[v]);
    }
    return nodeOfVertex[v];
  };
  for (int edge = 0; edge < mesh.NumberOfEdges(); ++edge)
  {
    const int h = mesh.EdgeHalfEdgeOf(edge);
    const int a = mesh.From(h), b = mesh.To(h);
    if (!regular(a) || !regular(b))
    {
      continue;
    }
    const double flip = t[a].dot(t[b]) < 0.0 ? -1.0 : 1.0;
    const double ea = derivative(a), eb = derivative(b);
    if (sign(ea) == flip * sign(eb))
    {
      continue;
    }
    if (ea == 0.0 && eb == 0.0)
    {
      nodeOfEdge[edge] = vertexNode(a);
      secondNodeOfEdge[edge] = vertexNode(b);
      continue;
    }
    const double w = std::abs(ea) / (std::abs(ea) + std::abs(eb));
    if (w == 0.0 || w == 1.0)
    {
      nodeOfEdge[edge] = vertexNode(w == 0.0 ? a : b);
      continue;
    }
    nodeOfEdge[edge] = static_cast<int>(nodes.size());
    nodes.push_back({ (1.0 - w) * mesh.Point(a) + w * mesh.Point(b), { a, b, w } });
    nodeCurvature.push_back((1.0 - w) * k[a] + w * k[b]);
  }

  // 2. Per triangle: join its two crossings when e decreases along t across
  // it (k has a maximum: a ridge) or increases (a minimum: a valley). With the
  // three directions oriented alike, a triangle has zero or two sign changes;
  // three mean the directions turn too much to be oriented (an umbilic).
  std::vector<Segment> segments;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    int crossing[6];
    int count = 0;
    for (int c = 0; c < 3; ++c)
    {
      const int edge = mesh.EdgeOf(3 * f + c);
      for (int node : { nodeOfEdge[edge], secondNodeOfEdge[edge] })
      {
        if (node >= 0 && std::find(crossing, crossing + count, node) == crossing + count)
        {
          crossing[count++] = node;
        }
      }
    }
    if (count != 2)
    {
      continue;
    }
    const Triangle& tri = mesh.Face(f);
    const Vec3& n = mesh.FaceNormal(f);
    const double area2 = 2.0 * mesh.FaceArea(f);
    Vec3 gradient = Vec3::Zero();
    Vec3 direction = Vec3::Zero();
    for (int c = 0; c < 3; ++c)
    {
      const int v = tri[c];
      const double s = t[tri[0]].dot(t[v]) < 0.0 ? -1.0 : 1.0;
      // Gradient of the linear interpolant: the hat function of corner c
      // rises towards it, perpendicular to the opposite edge.
      const Vec3 opposite = mesh.Point(tri[(c + 2) % 3]) - mesh.Point(tri[(c + 1) % 3]);
      gradient += (s * derivative(v) / area2) * n.cross(opposite);
      direction += s * t[v];
    }
    const double slope = gradient.dot(direction);
    if (ridge ? !(slope < 0.0) : !(slope > 0.0))
    {
      continue; // an extremum of the other kind
    }
    const int p = std::min(crossing[0], crossing[1]), q = std::max(crossing[0], crossing[1]);
    const double length = (nodes[p].Point - nodes[q].Point).norm();
    segments.push_back(
      { p, q, 0.5 * (std::abs(nodeCurvature[p]) + std::abs(nodeCurvature[q])) * length });
  }
  // Both triangles of an edge between crest vertices may join them: once is enough.
  std::sort(segments.begin(), segments.end(),
    [](const Segment& x, const Segment& y) { return x.A != y.A ? x.A < y.A : x.B < y.B; });
  segments.erase(std::unique(segments.begin(), segments.end(),
                   [](const Segment& x, const Segment& y) { return x.A == y.A && x.B == y.B; }),
    segments.end());
  this->Chain(nodes, segments, type);
}

void CrestLines::ExtractFeatureEdges(
  const SurfaceMesh& mesh, double featureAngle, std::vector<char>& featureVertex)
{
  std::vector<Node> nodes;
  std::vector<int> nodeOfVertex(mesh.NumberOfVertices(), -1);
  auto node = [&](int v) {
    if (nodeOfVertex[v] < 0)
    {
      nodeOfVertex[v] = static_cast<int>(nodes.size());
      nodes.push_back({ mesh.Point(v), { v, v, 0.0 } });
      featureVertex[v] = 1;
    }
    return nodeOfVertex[v];
  };
  const double scale = 1.0 / mesh.MeanEdgeLength();
  std::vector<Segment> segments;
  for (int edge = 0; edge < mesh.NumberOfEdges(); ++edge)
  {
    const int h = mesh.EdgeHalfEdgeOf(edge);
    const int twin = mesh.Twin(h);
    if (twin < 0)
    {
      continue; // boundary edges have no dihedral angle
    }
    const Vec3& n1 = mesh.FaceNormal(SurfaceMesh::FaceOf(h));
    const Vec3& n2 = mesh.FaceNormal(SurfaceMesh::FaceOf(twin));
    const double angle = std::atan2(n1.cross(n2).norm(), n1.dot(n2));
    if (angle > featureAngle)
    {
      const int a = mesh.From(h), b = mesh.To(h);
      const double length = (mesh.Point(b) - mesh.Point(a)).norm();
      segments.push_back({ node(a), node(b), angle * length * scale });
    }
  }
  this->Chain(nodes, segments, FeatureEdge);
}

// Long by design: the node-to-segment rows, the open lines from ends and
// junctions and the closed loops left over walk the same used-segment flags.
void CrestLines::Chain(
  const std::vector<Node>& nodes, const std::vector<Segment>& segments, LineType type)
{
  const int nn = static_cast<int>(nodes.size());
  const int ns = static_cast<int>(segments.size());
  // Segments of each node (compressed rows).
  std::vector<int> start(nn + 1, 0);
  for (const Segment& s : segments)
  {
    ++start[s.A + 1];
    ++start[s.B + 1];
  }
  for (int i = 0; i < nn; ++i)
  {
    start[i + 1] += start[i];
  }
  std::vector<int> incident(2 * ns);
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int s = 0; s < ns; ++s)
    {
      incident[fill[segments[s].A]++] = s;
      incident[fill[segments[s].B]++] = s;
    }
  }
  auto degree = [&](int n) { return start[n + 1] - start[n]; };

  std::vector<int> pointOf(nn, -1);
  auto point = [&](int n) {
    if (pointOf[n] < 0)
    {
      pointOf[n] = static_cast<int>(this->OutPoints.size());
      this->OutPoints.push_back(nodes[n].Point);
      this->OutLocations.push_back(nodes[n].Where);
    }
    return pointOf[n];
  };
  std::vector<char> used(ns, 0);
  auto walk = [&](int first, int s) {
    Line line{ type, 0.0, 0.0, false, { point(first) } };
    int current = first;
    while (true)
    {
      used[s] = 1;
      const int next = segments[s].A == current ? segments[s].B : segments[s].A;
      line.Strength += segments[s].Strength;
      line.Length += (nodes[next].Point - nodes[current].Point).norm();
      line.PointIds.push_back(point(next));
      if (next == first)
      {
        line.Closed = true;
        break;
      }
      if (degree(next) != 2)
      {
        break; // a line end or a junction
      }
      const int s0 = incident[start[next]], s1 = incident[start[next] + 1];
      s = s0 == s ? s1 : s0;
      if (used[s])
      {
        break;
      }
      current = next;
    }
    this->OutLines.push_back(std::move(line));
  };
  // Open lines start at ends and junctions; what is left are closed loops.
  for (int pass = 0; pass < 2; ++pass)
  {
    for (int n = 0; n < nn; ++n)
    {
      if ((pass == 0) == (degree(n) == 2))
      {
        continue;
      }
      for (int i = start[n]; i < start[n + 1]; ++i)
      {
        if (!used[incident[i]])
        {
          walk(n, incident[i]);
        }
      }
    }
  }
}

void CrestLines::Finish(const Options& options)
{
  std::vector<Line> kept;
  for (Line& line : this->OutLines)
  {
    if (line.PointIds.size() >= 2 && line.Strength >= options.MinimumStrength &&
      line.Length >= options.MinimumLength)
    {
      kept.push_back(std::move(line));
    }
  }
  std::stable_sort(kept.begin(), kept.end(),
    [](const Line& a, const Line& b) { return a.Strength > b.Strength; });

  // Keep only the points the kept lines use, in line order.
  std::vector<int> remap(this->OutPoints.size(), -1);
  std::vector<Vec3> points;
  std::vector<Location> locations;
  for (Line& line : kept)
  {
    for (int& id : line.PointIds)
    {
      if (remap[id] < 0)
      {
        remap[id] = static_cast<int>(points.size());
        points.push_back(this->OutPoints[id]);
        locations.push_back(this->OutLocations[id]);
      }
      id = remap[id];
    }
  }
  // Tangents by central differences (one-sided at open ends); a point shared
  // by several lines (a junction) keeps the tangent of the strongest.
  std::vector<Vec3> tangents(points.size(), Vec3::Zero());
  std::vector<char> done(points.size(), 0);
  for (const Line& line : kept)
  {
    const std::vector<int>& ids = line.PointIds;
    const int n = static_cast<int>(ids.size()) - (line.Closed ? 1 : 0);
    for (int i = 0; i < n; ++i)
    {
      if (done[ids[i]])
      {
        continue;
      }
      const int before = i > 0 ? ids[i - 1] : (line.Closed ? ids[n - 1] : ids[i]);
      const int after = i + 1 < static_cast<int>(ids.size()) ? ids[i + 1] : ids[i];
      const Vec3 d = points[after] - points[before];
      const double length = d.norm();
      tangents[ids[i]] = length > 0.0 ? Vec3(d / length) : Vec3::Zero();
      done[ids[i]] = 1;
    }
  }
  this->OutPoints.swap(points);
  this->OutLocations.swap(locations);
  this->OutTangents.swap(tangents);
  this->OutLines.swap(kept);
}

} // namespace rap
