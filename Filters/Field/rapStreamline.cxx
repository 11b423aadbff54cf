#include "rapStreamline.h"

#include "rapMath.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace rap
{

namespace
{
// d turned about n to the branch (of n) nearest to heading.
Vec3 NearestBranch(const Vec3& d, const Vec3& n, const Vec3& heading, int symmetry)
{
  Vec3 best = d;
  double bestDot = -HUGE_VAL;
  for (int k = 0; k < symmetry; ++k)
  {
    const double a = k * rap::TwoPi / symmetry;
    const Vec3 b = std::cos(a) * d + std::sin(a) * n.cross(d);
    if (b.dot(heading) > bestDot)
    {
      bestDot = b.dot(heading);
      best = b;
    }
  }
  return best;
}

// The field's direction at point p of face f, on the branch nearest heading,
// in f's plane; zero where the corners disagree too much to say.
Vec3 FieldAt(const SurfaceMesh& mesh, const std::vector<Vec3>& field, int f, const Vec3& p,
  const Vec3& heading, int symmetry)
{
  const Triangle& t = mesh.Face(f);
  const Vec3& n = mesh.FaceNormal(f);
  const Vec3 a = mesh.Point(t[0]), b = mesh.Point(t[1]), c = mesh.Point(t[2]);
  const double area = (b - a).cross(c - a).dot(n);
  if (!(std::abs(area) > 0.0))
  {
    return Vec3::Zero();
  }
  const double wa = (b - p).cross(c - p).dot(n) / area;
  const double wb = (c - p).cross(a - p).dot(n) / area;
  const double w[3] = { wa, wb, 1.0 - wa - wb };
  Vec3 sum = Vec3::Zero();
  for (int k = 0; k < 3; ++k)
  {
    sum += std::max(0.0, w[k]) *
      NearestBranch(field[t[k]], mesh.VertexNormal(t[k]), heading, symmetry);
  }
  sum -= sum.dot(n) * n;
  return sum.norm() > 0.3 ? Vec3(sum.normalized()) : Vec3::Zero();
}

// Where the ray p + s dir leaves face f: the half-edge and the parameter
// along it; -1 if it does not (a degenerate face or direction).
int Exit(const SurfaceMesh& mesh, int f, const Vec3& p, const Vec3& dir, int entry, double& s,
  Vec3& q, double& along)
{
  const Vec3& n = mesh.FaceNormal(f);
  int best = -1;
  double bestS = HUGE_VAL;
  for (int k = 0; k < 3; ++k)
  {
    const int h = 3 * f + k;
    if (h == entry)
    {
      continue;
    }
    const Vec3 a = mesh.Point(mesh.From(h)), b = mesh.Point(mesh.To(h));
    // Solve p + s dir = a + u (b - a) in the plane: cross both sides with n.
    const Vec3 e = b - a;
    const double denominator = dir.cross(e).dot(n);
    if (std::abs(denominator) < 1e-300)
    {
      continue;
    }
    const double si = (a - p).cross(e).dot(n) / denominator;
    const double u = (a - p).cross(dir).dot(n) / denominator;
    if (si > 1e-12 && u >= -1e-9 && u <= 1.0 + 1e-9 && si < bestS)
    {
      bestS = si;
      best = h;
      along = u;
    }
  }
  if (best >= 0)
  {
    s = bestS;
    q = p + bestS * dir;
  }
  return best;
}

// The nearer end of half-edge h to point q.
int NearerEnd(const SurfaceMesh& mesh, int h, const Vec3& q)
{
  const int a = mesh.From(h), b = mesh.To(h);
  return (mesh.Point(a) - q).squaredNorm() <= (mesh.Point(b) - q).squaredNorm() ? a : b;
}

// The fan face of v whose corner holds direction d (or the nearest one).
int StartFace(const SurfaceMesh& mesh, int v, const Vec3& d)
{
  int best = -1;
  double bestScore = -HUGE_VAL;
  for (int k = 0; k < mesh.NumberOfFanFaces(v); ++k)
  {
    const int f = mesh.SpokeFace(v, k);
    const Triangle& t = mesh.Face(f);
    const int c = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
    const Vec3 e1 = (mesh.Point(t[(c + 1) % 3]) - mesh.Point(v)).normalized();
    const Vec3 e2 = (mesh.Point(t[(c + 2) % 3]) - mesh.Point(v)).normalized();
    const Vec3& n = mesh.FaceNormal(f);
    const Vec3 dp = (d - d.dot(n) * n).normalized();
    // Inside the corner: on the inner side of both edges.
    const bool inside = e1.cross(dp).dot(n) >= 0.0 && dp.cross(e2).dot(n) >= 0.0;
    const double score = (inside ? 2.0 : 0.0) + dp.dot((e1 + e2).normalized());
    if (score > bestScore)
    {
      bestScore = score;
      best = f;
    }
  }
  return best;
}

// Drops loops of at most `loop` steps from a vertex path (a -> b -> a, or
// round a few edges back to a vertex it just left).
void EraseShortLoops(std::vector<int>& path, int loop)
{
  std::vector<int> kept;
  std::unordered_map<int, size_t> at;
  for (int v : path)
  {
    auto it = at.find(v);
    if (it != at.end() && kept.size() - it->second <= static_cast<size_t>(loop))
    {
      for (size_t k = it->second + 1; k < kept.size(); ++k)
      {
        at.erase(kept[k]);
      }
      kept.resize(it->second + 1);
      continue;
    }
    at[v] = kept.size();
    kept.push_back(v);
  }
  path.swap(kept);
}

// Where a streamline is: inside Face (entered over half-edge Entry, -1 when
// it entered from a vertex), at Point, heading along Heading.
struct Walk
{
  int Face = -1, Entry = -1;
  Vec3 Point, Heading;

  // Into the fan face of vertex v that holds direction d, just inside it (a
  // line through a vertex, as one along the mesh's edges is, goes on there).
  bool Enter(const SurfaceMesh& mesh, int v, const Vec3& d)
  {
    this->Face = mesh.IsUsedVertex(v) ? StartFace(mesh, v, d) : -1;
    if (this->Face < 0)
    {
      return false;
    }
    const Triangle& t = mesh.Face(this->Face);
    this->Point = 0.999 * mesh.Point(v) +
      0.001 * (mesh.Point(t[0]) + mesh.Point(t[1]) + mesh.Point(t[2])) / 3.0;
    const Vec3& n = mesh.FaceNormal(this->Face);
    this->Heading = d - d.dot(n) * n;
    this->Heading = this->Heading.norm() > 0.0 ? Vec3(this->Heading.normalized()) : this->Heading;
    this->Entry = -1;
    return true;
  }

  // Over the hinge of half-edge h, left at q heading along w, into the next face.
  void Cross(const SurfaceMesh& mesh, int h, const Vec3& q, const Vec3& w)
  {
    const int twin = mesh.Twin(h);
    const int g = SurfaceMesh::FaceOf(twin);
    const Vec3 e = (mesh.Point(mesh.To(h)) - mesh.Point(mesh.From(h))).normalized();
    this->Heading =
      w.dot(e) * e + w.dot(mesh.FaceNormal(this->Face).cross(e)) * mesh.FaceNormal(g).cross(e);
    this->Heading.normalize();
    this->Point = q;
    this->Face = g;
    this->Entry = twin;
  }
};

// One step across the walk's face.
struct Step
{
  int Edge = -1;       // the half-edge it leaves by, -1 if none
  Vec3 Heading;        // the field's heading it took
  double Length = 0.0; // from the walk's point to Exit
  Vec3 Exit;
  double Along = 0.5; // Exit's parameter along Edge
};

// Midpoint rule: the heading at the start of the step, then at its middle
// (taken when it leaves the face too and does not turn back; its exit's
// length and point stand either way).
Step MidpointStep(
  const SurfaceMesh& mesh, const std::vector<Vec3>& field, int symmetry, const Walk& at)
{
  Step step;
  const int f = at.Face;
  step.Heading = FieldAt(mesh, field, f, at.Point, at.Heading, symmetry);
  step.Edge = step.Heading.squaredNorm() > 0.0
    ? Exit(mesh, f, at.Point, step.Heading, at.Entry, step.Length, step.Exit, step.Along)
    : -1;
  if (step.Edge >= 0)
  {
    const Vec3 wm =
      FieldAt(mesh, field, f, at.Point + 0.5 * step.Length * step.Heading, step.Heading, symmetry);
    double um = 0.5;
    const int hm = wm.squaredNorm() > 0.0
      ? Exit(mesh, f, at.Point, wm, at.Entry, step.Length, step.Exit, um)
      : -1;
    if (hm >= 0 && wm.dot(at.Heading) > -0.5)
    {
      step.Edge = hm;
      step.Heading = wm;
      step.Along = um;
    }
  }
  return step;
}
}

Streamline TraceStreamline(const SurfaceMesh& mesh, const std::vector<Vec3>& field, int start,
  const Vec3& heading, const std::function<bool(int)>& stop, const StreamlineOptions& options)
{
  Streamline line;
  line.Points.push_back(mesh.Point(start));
  line.Vertices.push_back(start);
  Walk at;
  at.Heading = heading;
  if (!at.Enter(mesh, start, heading))
  {
    line.Reason = Streamline::End::Singular;
    return line;
  }
  // The faces run through so far: a line that comes back into one is stuck
  // (it circles a vertex where the field turns back, taking steps ever
  // shorter than an edge, or closes on itself) and ends there, rather than
  // running on to MaximumFaces.
  std::unordered_set<int> visited;
  for (int faces = 0; faces < options.MaximumFaces; ++faces)
  {
    if (!visited.insert(at.Face).second)
    {
      line.Reason = Streamline::End::Singular;
      break;
    }
    line.Faces.push_back(at.Face);
    const Step step = MidpointStep(mesh, field, options.Symmetry, at);
    const int h = step.Edge;
    if (h < 0 || step.Heading.dot(at.Heading) < -0.5)
    {
      line.Reason = Streamline::End::Singular;
      break;
    }
    line.Length += step.Length;
    line.Points.push_back(step.Exit);
    const int v = NearerEnd(mesh, h, step.Exit);
    if (v != line.Vertices.back())
    {
      line.Vertices.push_back(v);
    }
    const int twin = mesh.Twin(h);
    if (twin < 0 || stop(h) || line.Length > options.MaximumLength)
    {
      line.Reason = twin < 0 ? Streamline::End::Boundary
        : line.Length > options.MaximumLength ? Streamline::End::Length
                                              : Streamline::End::Stopped;
      break;
    }
    if (step.Along < 1e-3 || step.Along > 1.0 - 1e-3)
    {
      // Through a vertex: on from there, into the face that holds the heading.
      if (!at.Enter(mesh, v, step.Heading))
      {
        line.Reason = Streamline::End::Singular;
        break;
      }
      continue;
    }
    at.Cross(mesh, h, step.Exit, step.Heading);
  }
  EraseShortLoops(line.Vertices, 8);
  return line;
}

} // namespace rap
