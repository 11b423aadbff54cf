#include "rapTileVertices.h"

#include "rapTileFrame.h"
#include "vtkRAPArrays.h"

#include <Eigen/Dense>

#include <cmath>
#include <cstring>
#include <utility>

namespace rap {

TileVertexBuilder::TileVertexBuilder(const TileVertexInput& input, vtkIdType corners)
  : In(input)
{
  const size_t reserve = static_cast<size_t>(corners);
  this->Out.Points.reserve(3 * reserve);
  this->Out.Normals.reserve(3 * reserve);
  this->Out.Coordinates.reserve(3 * reserve);
  this->Out.InputPoint.reserve(reserve);
  this->Out.Triangles.reserve(reserve + 3);
  this->Out.InputCell.reserve(reserve / 3 + 1);
  this->FirstShared.assign(static_cast<size_t>(input.NumberOfPoints), -1);
  this->Keys.reserve(reserve);
  this->NextShared.reserve(reserve);
}

void TileVertexBuilder::AddPolygon(vtkIdType cellId, vtkIdType n, const vtkIdType* pts)
{
  for (vtkIdType k = static_cast<vtkIdType>(this->Identity.size()); k < n; ++k)
  {
    this->Identity.push_back(static_cast<int>(k));
  }
  if (n >= 3)
  {
    this->Add(cellId, n, pts, this->Identity.data(), n, n == 4);
  }
}

void TileVertexBuilder::AddStrip(vtkIdType cellId, vtkIdType n, const vtkIdType* pts)
{
  for (vtkIdType k = 0; k + 2 < n; ++k)
  {
    const bool odd = k % 2 != 0;
    const int corner[3] = {
      static_cast<int>(odd ? k + 1 : k), static_cast<int>(odd ? k : k + 1), static_cast<int>(k + 2)
    };
    const vtkIdType tri[3] = { pts[corner[0]], pts[corner[1]], pts[corner[2]] };
    this->Add(cellId, 3, tri, corner, n, false);
  }
}

TileVertices TileVertexBuilder::Finish()
{
  this->Out.TileObjectSize = this->SizeWeight > 0.0 ? this->SizeSum / this->SizeWeight : 0.0;
  return std::move(this->Out);
}

// The corners' RAP coordinates into Q: per-corner values, texture
// coordinates, or the quad's own corners; false when there are none.
bool TileVertexBuilder::Coordinates(vtkIdType cellId,
  vtkIdType n,
  const vtkIdType* pts,
  const int* corner,
  vtkIdType cellSize,
  bool quad)
{
  this->Q.assign(n, Eigen::Vector2d::Zero());
  if (this->In.Corners && this->In.CornerComponents >= 2 * cellSize)
  {
    const double* c = this->In.Corners + cellId * this->In.CornerComponents;
    for (vtkIdType k = 0; k < n; ++k)
    {
      this->Q[k] = { c[2 * corner[k]], c[2 * corner[k] + 1] };
    }
  }
  else if (this->In.TCoords)
  {
    for (vtkIdType k = 0; k < n; ++k)
    {
      this->Q[k] = { this->In.TCoords[2 * pts[k]], this->In.TCoords[2 * pts[k] + 1] };
    }
  }
  else if (quad)
  {
    this->Q = { { 0.0, 0.0 }, { 1.0, 0.0 }, { 1.0, 1.0 }, { 0.0, 1.0 } };
  }
  else
  {
    ++this->Out.WithoutCoordinates;
    return false;
  }
  bool finite = true;
  for (const Eigen::Vector2d& q : this->Q)
  {
    finite = finite && q.allFinite();
  }
  return finite;
}

// The direction slice: the slice value, or the direction's slice in the
// cell's frame (the rule of vtkRAPOrient, rapTileFrame), then the sign rule.
bool TileVertexBuilder::SliceOf(vtkIdType cellId,
  vtkIdType n,
  const vtkIdType* pts,
  const TileFrame& frame,
  double& slice) const
{
  const TileVertexInput& a = this->In;
  int s = 0;
  if (a.Slice)
  {
    const double value = std::round(a.Slice[cellId]);
    if (!(value >= 0.0))
    {
      return false;
    }
    s = static_cast<int>(std::fmod(value, static_cast<double>(a.Slices)));
  }
  else if (a.Direction)
  {
    Eigen::Vector3d w = Eigen::Vector3d::Zero(), first = Eigen::Vector3d::Zero();
    for (vtkIdType k = 0; k < (a.DirectionOnPoints ? n : 1); ++k)
    {
      const double* d = a.Direction + 3 * (a.DirectionOnPoints ? pts[k] : cellId);
      const Eigen::Vector3d v(d[0], d[1], d[2]);
      w += v;
      first = k == 0 ? v : first;
    }
    if (a.DirectionOnPoints && w.norm() < 1e-6 * first.norm())
    {
      w = first;
    }
    s = SliceOfDirection(frame, w, a.Slices);
    if (s < 0)
    {
      return false;
    }
  }
  double signSum = 0.0;
  for (vtkIdType k = 0; a.Sign && k < (a.SignOnPoints ? n : 1); ++k)
  {
    signSum += a.Sign[a.SignOnPoints ? pts[k] : cellId];
  }
  slice = vtkRAPArrays::SignedSlice(s, signSum, a.Slices);
  return true;
}

// The world size of one tile, weighted by the polygon's area (P holds it).
void TileVertexBuilder::AddSize(vtkIdType n, const TileFrame& frame)
{
  // World area of one unit of coordinate area: a tile's area.
  const double tileArea = frame.col(0).cross(frame.col(1)).norm();
  double worldArea = 0.0;
  for (vtkIdType k = 1; k + 1 < n; ++k)
  {
    worldArea += 0.5 * (this->P[k] - this->P[0]).cross(this->P[k + 1] - this->P[0]).norm();
  }
  if (tileArea > 0.0)
  {
    this->SizeSum += worldArea * std::sqrt(tileArea);
    this->SizeWeight += worldArea;
  }
}

// The vertex of point with these attributes: an existing one whose key
// agrees (bit for bit in s and t), else a new one.
vtkIdType TileVertexBuilder::VertexOf(vtkIdType point, float s, float t, float slice)
{
  vtkIdType id = this->FirstShared[point];
  while (id >= 0)
  {
    const Key& k = this->Keys[id];
    if (k.Point == point && std::memcmp(&k.S, &s, sizeof(float)) == 0 &&
        std::memcmp(&k.T, &t, sizeof(float)) == 0 && k.Slice == slice)
    {
      return id;
    }
    id = this->NextShared[id];
  }
  id = static_cast<vtkIdType>(this->Keys.size());
  const double* p = this->In.Points + 3 * point;
  const float* nrm = this->In.Normals + 3 * point;
  this->Out.Points.insert(this->Out.Points.end(), p, p + 3);
  this->Out.Normals.insert(this->Out.Normals.end(), nrm, nrm + 3);
  this->Out.Coordinates.insert(this->Out.Coordinates.end(), { s, t, slice });
  this->Out.InputPoint.push_back(point);
  this->Keys.push_back({ point, s, t, slice });
  this->NextShared.push_back(this->FirstShared[point]);
  this->FirstShared[point] = id;
  return id;
}

void TileVertexBuilder::Add(vtkIdType cellId,
  vtkIdType n,
  const vtkIdType* pts,
  const int* corner,
  vtkIdType cellSize,
  bool quad)
{
  this->P.resize(n);
  for (vtkIdType k = 0; k < n; ++k)
  {
    const double* p = this->In.Points + 3 * pts[k];
    this->P[k] = { p[0], p[1], p[2] };
  }
  bool pattern = this->Coordinates(cellId, n, pts, corner, cellSize, quad);
  if (pattern && this->In.Singular && this->In.Singular[cellId] != 0.0)
  {
    pattern = false;
  }
  // Affine fit P ~ Pc + J (Q - Qc): J maps coordinate directions to space.
  TileFrame frame = TileFrame::Zero();
  pattern = pattern && FitTileFrame(this->P.data(), this->Q.data(), this->P.size(), frame);
  double slice = 0.0;
  pattern = pattern && this->SliceOf(cellId, n, pts, frame, slice);
  if (pattern)
  {
    this->AddSize(n, frame);
  }
  const float sliceValue = pattern ? static_cast<float>(slice) : -1.0f;
  this->Ids.resize(n);
  for (vtkIdType k = 0; k < n; ++k)
  {
    this->Ids[k] = this->VertexOf(pts[k],
      static_cast<float>(pattern ? this->Q[k].x() : 0.0),
      static_cast<float>(pattern ? this->Q[k].y() : 0.0),
      sliceValue);
  }
  for (vtkIdType k = 1; k + 1 < n; ++k)
  {
    this->Out.Triangles.insert(
      this->Out.Triangles.end(), { this->Ids[0], this->Ids[k], this->Ids[k + 1] });
    this->Out.InputCell.push_back(cellId);
  }
}

} // namespace rap
