#include "vtkFlowAdjust.h"

#include "rapFlowAdjust.h"
#include "rapPolyData.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkFlowAdjust);
vtkCxxSetObjectMacro(vtkFlowAdjust, Camera, vtkCamera);

vtkFlowAdjust::vtkFlowAdjust()
  : Camera(nullptr)
  , AspectRatio(1.0)
  , Alpha(1.0)
  , Beta(0.0)
  , CollapseThreshold(0.02)
  , NumberOfDirections(36)
  , RegionArrayName(nullptr)
  , DirectionArrayName(nullptr)
  , SliceArrayName(nullptr)
  , ReversedArrayName(nullptr)
  , NumberOfRegions(0)
  , NumberOfReversedRegions(0)
  , InitialEnergy(0.0)
  , FinalEnergy(0.0)
{
  this->SetRegionArrayName("RegionId");
  this->SetDirectionArrayName("RAPDirection");
  this->SetSliceArrayName("RAPSlice");
  this->SetReversedArrayName("FlowReversed");
}

vtkFlowAdjust::~vtkFlowAdjust()
{
  this->SetCamera(nullptr);
  this->SetRegionArrayName(nullptr);
  this->SetDirectionArrayName(nullptr);
  this->SetSliceArrayName(nullptr);
  this->SetReversedArrayName(nullptr);
}

vtkMTimeType vtkFlowAdjust::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Camera)
  {
    t = std::max(t, this->Camera->GetMTime());
  }
  return t;
}

int vtkFlowAdjust::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->NumberOfRegions = 0;
  this->NumberOfReversedRegions = 0;
  this->InitialEnergy = this->FinalEnergy = 0.0;
  output->ShallowCopy(input);
  if (input->GetNumberOfPoints() == 0)
  {
    return 1;
  }

  vtkDataArray* regions = this->RegionArrayName
    ? input->GetCellData()->GetArray(this->RegionArrayName)
    : nullptr;
  vtkDataArray* directions = this->DirectionArrayName
    ? input->GetPointData()->GetArray(this->DirectionArrayName)
    : nullptr;
  vtkDataArray* slices =
    this->SliceArrayName ? input->GetCellData()->GetArray(this->SliceArrayName) : nullptr;
  if (!regions || regions->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("vtkFlowAdjust needs a one-component cell array '"
      << (this->RegionArrayName ? this->RegionArrayName : "") << "' (vtkRAPOrient's region ids)");
    output->Initialize();
    return 0;
  }
  if (!directions || directions->GetNumberOfComponents() != 3)
  {
    vtkErrorMacro("vtkFlowAdjust needs a 3-component point array '"
      << (this->DirectionArrayName ? this->DirectionArrayName : "")
      << "' (vtkRAPOrient's oriented directions)");
    output->Initialize();
    return 0;
  }
  if (slices && slices->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("vtkFlowAdjust: slice array '" << this->SliceArrayName << "' has "
                                                 << slices->GetNumberOfComponents()
                                                 << " components; it needs 1");
    output->Initialize();
    return 0;
  }
  // What the loops below index by point and cell id must exist.
  std::string error;
  if (!rap::CheckPointIds(input, error) ||
    !rap::CheckArrayLength(regions, input, vtkDataObject::CELL, error) ||
    !rap::CheckArrayLength(directions, input, vtkDataObject::POINT, error) ||
    (slices && !rap::CheckArrayLength(slices, input, vtkDataObject::CELL, error)))
  {
    vtkErrorMacro("vtkFlowAdjust: " << error);
    output->Initialize();
    return 0;
  }

  // Compact region indices.
  const vtkIdType numCells = input->GetNumberOfCells();
  std::map<long long, int> regionIndex;
  std::vector<int> cellRegion(numCells, -1);
  const vtkIdType polyOffset = input->GetNumberOfVerts() + input->GetNumberOfLines();
  vtkCellArray* polys = input->GetPolys();
  for (vtkIdType c = polyOffset; c < polyOffset + polys->GetNumberOfCells(); ++c)
  {
    const long long r = static_cast<long long>(std::llround(regions->GetComponent(c, 0)));
    auto it = regionIndex.emplace(r, static_cast<int>(regionIndex.size())).first;
    cellRegion[c] = it->second;
  }
  const int nr = static_cast<int>(regionIndex.size());
  this->NumberOfRegions = nr;

  vtkNew<vtkUnsignedCharArray> reversed;
  reversed->SetName(this->ReversedArrayName);
  reversed->SetNumberOfTuples(numCells);
  reversed->Fill(0);
  output->GetCellData()->AddArray(reversed);
  if (!this->Camera || nr < 2)
  {
    return 1;
  }

  // Project points to picture units: the picture is 1000 units high.
  vtkMatrix4x4* m = this->Camera->GetCompositeProjectionTransformMatrix(this->AspectRatio, -1, 1);
  Eigen::Matrix4d proj;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      proj(i, j) = m->GetElement(i, j);
    }
  }
  auto project = [&](const Eigen::Vector3d& p, bool& inFront) -> Eigen::Vector2d {
    const Eigen::Vector4d h = proj * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
    inFront = h.w() > 0.0;
    return Eigen::Vector2d(500.0 * this->AspectRatio * h.x() / h.w(), 500.0 * h.y() / h.w());
  };
  double cameraPosition[3], projectionDirection[3];
  this->Camera->GetPosition(cameraPosition);
  this->Camera->GetDirectionOfProjection(projectionDirection);
  const bool parallel = this->Camera->GetParallelProjection() != 0;
  const Eigen::Vector3d eye(cameraPosition[0], cameraPosition[1], cameraPosition[2]);
  const Eigen::Vector3d dop(projectionDirection[0], projectionDirection[1], projectionDirection[2]);

  // Per visible cell: its projected area and unit projected direction.
  rap::RegionGraph graph;
  graph.Area.assign(nr, 0.0);
  graph.Direction.assign(nr, Eigen::Vector2d::Zero());
  std::vector<Eigen::Vector2d> cellDirection(numCells, Eigen::Vector2d::Zero());
  std::vector<char> visible(numCells, 0);
  std::vector<int> pointOwner(input->GetNumberOfPoints(), -1);
  const double scale = input->GetLength() > 0.0 ? 1e-3 * input->GetLength() : 1e-6;
  {
    auto it = vtk::TakeSmartPointer(polys->NewIterator());
    vtkIdType c = polyOffset;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++c)
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      for (vtkIdType k = 0; k < n; ++k)
      {
        if (pointOwner[ids[k]] < 0)
        {
          pointOwner[ids[k]] = cellRegion[c];
        }
      }
      if (n < 3)
      {
        continue;
      }
      Eigen::Vector3d centre = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
      Eigen::Vector3d dir = Eigen::Vector3d::Zero();
      std::vector<Eigen::Vector3d> p(n);
      for (vtkIdType k = 0; k < n; ++k)
      {
        input->GetPoint(ids[k], p[k].data());
        centre += p[k];
        Eigen::Vector3d d;
        directions->GetTuple(ids[k], d.data());
        dir += d;
      }
      centre /= static_cast<double>(n);
      for (vtkIdType k = 0; k < n; ++k)
      {
        normal += (p[k] - centre).cross(p[(k + 1) % n] - centre);
      }
      const Eigen::Vector3d toEye = parallel ? Eigen::Vector3d(-dop) : Eigen::Vector3d(eye - centre);
      if (!(normal.dot(toEye) > 0.0) || !(dir.norm() > 0.0) || !centre.allFinite())
      {
        continue;
      }
      bool front = true, allFront = true;
      std::vector<Eigen::Vector2d> q(n);
      for (vtkIdType k = 0; k < n; ++k)
      {
        q[k] = project(p[k], front);
        allFront = allFront && front;
      }
      double area = 0.0;
      for (vtkIdType k = 0; k < n; ++k)
      {
        const Eigen::Vector2d& a = q[k];
        const Eigen::Vector2d& b = q[(k + 1) % n];
        area += a.x() * b.y() - a.y() * b.x();
      }
      area = 0.5 * std::abs(area);
      bool f1 = true, f2 = true;
      const Eigen::Vector2d d2 =
        project(centre + scale * dir.normalized(), f1) - project(centre, f2);
      if (!allFront || !f1 || !f2 || !(d2.norm() > 0.0) || !(area > 0.0))
      {
        continue;
      }
      visible[c] = 1;
      cellDirection[c] = d2.normalized();
      graph.Area[cellRegion[c]] += area;
      graph.Direction[cellRegion[c]] += area * cellDirection[c];
    }
  }

  // Boundaries between visible cells of different regions.
  {
    std::unordered_map<long long, vtkIdType> firstCell;
    std::map<std::pair<int, int>, int> edgeIndex;
    const long long np = input->GetNumberOfPoints();
    auto it = vtk::TakeSmartPointer(polys->NewIterator());
    vtkIdType c = polyOffset;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++c)
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      for (vtkIdType k = 0; k < n; ++k)
      {
        const long long a = ids[k], b = ids[(k + 1) % n];
        const long long key = std::min(a, b) * np + std::max(a, b);
        auto found = firstCell.find(key);
        if (found == firstCell.end())
        {
          firstCell.emplace(key, c);
          continue;
        }
        const vtkIdType other = found->second;
        const int ra = cellRegion[other], rb = cellRegion[c];
        if (ra == rb || !visible[other] || !visible[c])
        {
          continue;
        }
        Eigen::Vector3d pa, pb;
        input->GetPoint(a, pa.data());
        input->GetPoint(b, pb.data());
        bool f = true;
        const double length = (project(pa, f) - project(pb, f)).norm();
        const auto pair = std::make_pair(std::min(ra, rb), std::max(ra, rb));
        auto e = edgeIndex.find(pair);
        if (e == edgeIndex.end())
        {
          e = edgeIndex.emplace(pair, static_cast<int>(graph.Edges.size())).first;
          rap::RegionGraph::Edge edge;
          edge.A = pair.first;
          edge.B = pair.second;
          graph.Edges.push_back(edge);
        }
        graph.Edges[e->second].Length += length;
        graph.Edges[e->second].Parallel +=
          length * std::abs(cellDirection[other].dot(cellDirection[c]));
      }
    }
  }

  rap::FlowAdjustOptions options;
  options.Alpha = this->Alpha;
  options.Beta = this->Beta;
  options.CollapseThreshold = this->CollapseThreshold;
  const rap::FlowAdjustResult result = rap::ChooseRegionSigns(graph, options);
  this->InitialEnergy = result.InitialEnergy;
  this->FinalEnergy = result.FinalEnergy;
  for (int s : result.Signs)
  {
    this->NumberOfReversedRegions += s < 0 ? 1 : 0;
  }
  if (this->NumberOfReversedRegions == 0)
  {
    return 1;
  }

  // Apply: turn the slices of reversed regions by half a turn, negate the
  // directions their points carry.
  vtkSmartPointer<vtkDataArray> newDirections =
    vtkSmartPointer<vtkDataArray>::Take(directions->NewInstance());
  newDirections->DeepCopy(directions);
  for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
  {
    if (pointOwner[p] >= 0 && result.Signs[pointOwner[p]] < 0)
    {
      for (int k = 0; k < 3; ++k)
      {
        newDirections->SetComponent(p, k, -directions->GetComponent(p, k));
      }
    }
  }
  output->GetPointData()->AddArray(newDirections);
  vtkSmartPointer<vtkDataArray> newSlices;
  if (slices)
  {
    newSlices = vtkSmartPointer<vtkDataArray>::Take(slices->NewInstance());
    newSlices->DeepCopy(slices);
  }
  const int half = this->NumberOfDirections / 2;
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    if (cellRegion[c] < 0 || result.Signs[cellRegion[c]] > 0)
    {
      continue;
    }
    reversed->SetValue(c, 1);
    if (newSlices)
    {
      const double s = slices->GetComponent(c, 0);
      if (s >= 0.0)
      {
        newSlices->SetComponent(
          c, 0, std::fmod(std::round(s) + half, static_cast<double>(this->NumberOfDirections)));
      }
    }
  }
  if (newSlices)
  {
    output->GetCellData()->AddArray(newSlices);
  }
  return 1;
}

void vtkFlowAdjust::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto name = [](const char* s) { return s ? s : "(none)"; };
  os << indent << "Camera: " << this->Camera << "\n";
  os << indent << "AspectRatio: " << this->AspectRatio << "\n";
  os << indent << "Alpha: " << this->Alpha << "\n";
  os << indent << "Beta: " << this->Beta << "\n";
  os << indent << "CollapseThreshold: " << this->CollapseThreshold << "\n";
  os << indent << "NumberOfDirections: " << this->NumberOfDirections << "\n";
  os << indent << "RegionArrayName: " << name(this->RegionArrayName) << "\n";
  os << indent << "DirectionArrayName: " << name(this->DirectionArrayName) << "\n";
  os << indent << "SliceArrayName: " << name(this->SliceArrayName) << "\n";
  os << indent << "ReversedArrayName: " << name(this->ReversedArrayName) << "\n";
  os << indent << "NumberOfRegions: " << this->NumberOfRegions << "\n";
  os << indent << "NumberOfReversedRegions: " << this->NumberOfReversedRegions << "\n";
  os << indent << "InitialEnergy: " << this->InitialEnergy << "\n";
  os << indent << "FinalEnergy: " << this->FinalEnergy << "\n";
}
