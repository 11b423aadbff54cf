#include "vtkTensorFieldPropagate.h"

#include "vtkRAPArrays.h"
#include "rapArrayRanges.h"
#include "rapCurveSnap.h"
#include "rapFieldPropagation.h"
#include "rapPolyData.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

vtkStandardNewMacro(vtkTensorFieldPropagate);

// What an execution works on: the mesh, the VTK-free propagation on it
// (with the mesh's connection) and the curve index; kept between updates
// while the input surface stays the same (ReuseMesh).
struct vtkTensorFieldPropagate::Core
{
  rap::PolyDataMesh Surface;
  std::unique_ptr<rap::FieldPropagation> Propagation;
  std::unique_ptr<rap::CurveSnap> Snap;
  std::string BuildWarnings;
  rap::SurfaceKey Key; // what it was built from
};

vtkTensorFieldPropagate::vtkTensorFieldPropagate()
  : Symmetry(2)
  , Fallback(FALLBACK_SMOOTHEST)
  , ResolveZeroLines(false)
  , SoftGuidance(true)
  , SmoothingWeight(1.0)
  , CurveTolerance(0.01)
  , Solver(SOLVER_AUTOMATIC)
  , DirectSolverMaximumSize(rap::SolverChoice().DirectMaximumSize)
  , SolverTolerance(1e-5)
  , MaximumIterations(500)
  , FieldTensorArrayName(vtkRAPArrays::GetName(vtkRAPArrays::FIELD_TENSOR))
  , FieldDirectionArrayName(vtkRAPArrays::GetName(vtkRAPArrays::FIELD_DIRECTION))
  , FieldMagnitudeArrayName(vtkRAPArrays::GetName(vtkRAPArrays::FIELD_MAGNITUDE))
  , SingularityIndexArrayName(vtkRAPArrays::GetName(vtkRAPArrays::SINGULARITY_INDEX))
  , NumberOfConstrainedPoints(0)
  , NumberOfIterations(0)
  , NumberOfIntrinsicFlips(0)
  , NumberOfZeroLines(0)
  , NumberOfZeroLinePoints(0)
  , NumberOfCurveSegments(0)
  , NumberOfLocatedCurveSegments(0)
  , CurveSeconds(0.0)
  , SolveSeconds(0.0)
  , ReuseMesh(true)
  , MeshReused(false)
{
  this->SetNumberOfInputPorts(2);
  // Input arrays: 0 the field to propagate and 1 its mask (none by
  // default), 2 and 3 the curves' mesh locations.
  vtkRAPArrays::SetInputArray(this, 2, 1, vtkRAPArrays::SURFACE_EDGE);
  vtkRAPArrays::SetInputArray(this, 3, 1, vtkRAPArrays::SURFACE_EDGE_WEIGHT);
}

vtkTensorFieldPropagate::~vtkTensorFieldPropagate() = default;

void vtkTensorFieldPropagate::SetConstraintMaskArrayName(const char* name)
{
  if (name && *name)
  {
    this->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name);
  }
  else if (vtkRAPArrays::GetInputArrayName(this, 1))
  {
    this->GetInputArrayInformation(1)->Remove(vtkDataObject::FIELD_NAME());
    this->Modified();
  }
}

const char* vtkTensorFieldPropagate::GetConstraintMaskArrayName()
{
  return vtkRAPArrays::GetInputArrayName(this, 1);
}

void vtkTensorFieldPropagate::SetSurfaceEdgeArrayName(const char* name)
{
  vtkRAPArrays::SetInputArray(this, 2, 1, vtkRAPArrays::SURFACE_EDGE, name ? name : "");
}

const char* vtkTensorFieldPropagate::GetSurfaceEdgeArrayName()
{
  return vtkRAPArrays::GetInputArrayName(this, 2);
}

void vtkTensorFieldPropagate::SetSurfaceEdgeWeightArrayName(const char* name)
{
  vtkRAPArrays::SetInputArray(this, 3, 1, vtkRAPArrays::SURFACE_EDGE_WEIGHT, name ? name : "");
}

const char* vtkTensorFieldPropagate::GetSurfaceEdgeWeightArrayName()
{
  return vtkRAPArrays::GetInputArrayName(this, 3);
}

void vtkTensorFieldPropagate::ReleaseCache()
{
  this->Cache.reset();
}

vtkTensorFieldPropagate::Core* vtkTensorFieldPropagate::SurfaceCore(
  vtkPolyData* input, std::string& error)
{
  Core* core =
    rap::KeptSurface(this->Cache, this->ReuseMesh, input, this->MeshReused, error, [](Core& built) {
      built.BuildWarnings = built.Surface.Warnings();
      built.Propagation = std::make_unique<rap::FieldPropagation>(built.Surface.Mesh);
    });
  if (core && this->MeshReused)
  {
    core->Propagation->ClearInputs();
  }
  return core;
}

void vtkTensorFieldPropagate::SetCurvesConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkTensorFieldPropagate::SetCurvesData(vtkDataObject* curves)
{
  this->SetInputData(1, curves);
}

int vtkTensorFieldPropagate::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

bool vtkTensorFieldPropagate::ReadInputArrays(vtkPolyData* input, Core& core, std::string& error)
{
  vtkInformation* request = this->GetInputArrayInformation(0);
  const bool requested = request->Has(vtkDataObject::FIELD_NAME()) ||
    request->Has(vtkDataObject::FIELD_ATTRIBUTE_TYPE());
  const vtkIdType points = input->GetNumberOfPoints();
  bool haveData = false;
  if (requested)
  {
    int association = -1;
    vtkDataArray* array = this->GetInputArrayToProcess(0, input, association);
    const std::string name =
      request->Has(vtkDataObject::FIELD_NAME()) ? request->Get(vtkDataObject::FIELD_NAME()) : "";
    if (!array)
    {
      error = "the input has no point array '" + name + "' to propagate";
      return false;
    }
    if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
    {
      error = "the array to propagate ('" + name + "') must be a point array";
      return false;
    }
    if (!vtkRAPArrays::CheckField(input, array, -1, error))
    {
      return false;
    }
    if (array->GetNumberOfComponents() == 3)
    {
      std::vector<rap::Vec3> vectors;
      if (!rap::ReadVectors(array, vectors, error))
      {
        return false;
      }
      core.Propagation->SetDataVectors(core.Surface.ToVertices(std::move(vectors)));
    }
    else
    {
      std::vector<Eigen::Matrix3d> tensors;
      if (!rap::ReadSymmetricTensors(array, tensors, error))
      {
        return false;
      }
      core.Propagation->SetDataTensors(core.Surface.ToVertices(std::move(tensors)));
    }
    haveData = true;
  }
  if (const char* maskName = this->GetConstraintMaskArrayName())
  {
    const std::string name = maskName;
    int association = -1;
    vtkDataArray* mask = this->GetInputArrayToProcess(1, input, association);
    if (!mask || mask->GetNumberOfComponents() != 1 ||
        association != vtkDataObject::FIELD_ASSOCIATION_POINTS ||
        mask->GetNumberOfTuples() != points)
    {
      error = "the constraint mask '" + name +
              "' (input array 1) is not a one-component point array of the input";
      return false;
    }
    if (!haveData)
    {
      error = "a constraint mask ('" + name +
              "') needs an input array to propagate (SetInputArrayToProcess)";
      return false;
    }
    std::vector<char> hard(static_cast<size_t>(points));
    rap::DispatchArray(mask, [&](auto* typed) {
      vtkIdType i = 0;
      for (const auto value : vtk::DataArrayValueRange<1>(typed))
      {
        hard[i++] = static_cast<double>(value) != 0.0;
      }
    });
    core.Propagation->SetDataMask(core.Surface.ToVertices(std::move(hard)));
  }
  return true;
}

namespace
{
// Puts constraint curves' samples on mesh vertices (rap::CurveSnap): each
// sample goes to the corner nearest to it among the mesh faces nearest to it
// (NearestCorner). Every mesh edge may carry a curve; the curves snap to
// vertices, not edges, so no edge of a strip or fan is avoided. Curves made
// on this mesh (vtkCrestLines) say which face each segment lies in: no search
// then.
struct CurveSampler
{
  rap::CurveSnap& Snap;
  const std::vector<rap::MeshLocation>& Locations; // per curve point, or empty
  double RelativeTolerance;                        // CurveTolerance
  double Diagonal;                                 // of the mesh's bounds
  double Tolerance;                                // absolute
  double Reach;                                    // where the search stops
  double Step;                                     // between samples
  vtkIdType Segments = 0, LocatedSegments = 0;
  std::vector<int> Around; // faces around a located segment's face

  rap::MeshLocation Location(vtkIdType id) const
  {
    return this->Locations.empty() ? rap::MeshLocation() : this->Locations[id];
  }

  // Line `line`'s points into polyline; false when one is not finite or is
  // farther from the surface than the tolerance.
  bool ReadLine(vtkPolyData* curves, vtkIdType n, const vtkIdType* ids, vtkIdType line,
    std::vector<rap::Vec3>& polyline, std::string& error) const
  {
    polyline.resize(static_cast<size_t>(n));
    for (vtkIdType k = 0; k < n; ++k)
    {
      curves->GetPoint(ids[k], polyline[k].data());
      if (!polyline[k].allFinite())
      {
        error = "point " + std::to_string(ids[k]) + " of constraint curve " + std::to_string(line) +
          " has a NaN or infinite coordinate";
        return false;
      }
      const int face = this->Snap.LocationFace(this->Location(ids[k]));
      // A located point is no farther from the surface than from its
      // location (which is on the faces searched around it): no search then.
      if (face >= 0 &&
        (polyline[k] - this->Snap.LocationPoint(this->Location(ids[k]))).norm() <= this->Tolerance)
      {
        continue;
      }
      const double distance = face >= 0 ? this->Snap.DistanceAroundFace(polyline[k], face)
                                        : this->Snap.Nearest(polyline[k], this->Reach).Distance;
      if (distance > this->Tolerance)
      {
        error = "point " + std::to_string(ids[k]) + " of constraint curve " + std::to_string(line) +
          " is " + rap::CurveTooFar(distance, this->RelativeTolerance, this->Diagonal);
        return false;
      }
    }
    return true;
  }

  // The line's samples, every half edge length with both ends included, as
  // curve samples of propagation; a point between two segments is the end
  // sample of one and the first of the next: it is snapped once and gives
  // both segments' tangents. False where a chord leaves the surface.
  bool SampleLine(const std::vector<rap::Vec3>& polyline, const vtkIdType* ids, vtkIdType line,
    rap::FieldPropagation& propagation, std::string& error)
  {
    int previousEnd = -1;
    for (size_t k = 0; k + 1 < polyline.size(); ++k)
    {
      const rap::Vec3 tangent = polyline[k + 1] - polyline[k];
      const double length = tangent.norm();
      if (!(length > 0.0))
      {
        continue;
      }
      const int face = this->Snap.SegmentFace(this->Location(ids[k]), this->Location(ids[k + 1]));
      ++this->Segments;
      if (face >= 0)
      {
        ++this->LocatedSegments;
        this->Snap.FacesAround(face, this->Around);
      }
      const int samples = static_cast<int>(std::ceil(length / this->Step));
      for (int s = 0; s <= samples; ++s)
      {
        if (s == 0 && previousEnd >= 0)
        {
          propagation.AddCurveSample(previousEnd, tangent);
          continue;
        }
        double distance;
        const rap::Vec3 x = polyline[k] + (static_cast<double>(s) / samples) * tangent;
        const int vertex = face >= 0 ? this->Snap.NearestCornerAmong(x, this->Around, distance)
                                     : this->Snap.NearestCorner(x, distance, this->Reach);
        if (distance > this->Tolerance)
        {
          // A chord that cuts through the surface: where it snaps to is
          // arbitrary, so say so rather than guess.
          std::ostringstream text;
          text << "the segment between points " << ids[k] << " and " << ids[k + 1]
               << " of constraint curve " << line << " leaves the surface by " << distance
               << ", farther than the tolerance " << this->Tolerance
               << "; give the curve more points along the surface";
          error = text.str();
          return false;
        }
        propagation.AddCurveSample(vertex, tangent);
        previousEnd = vertex;
      }
    }
    return true;
  }
};
}

bool vtkTensorFieldPropagate::SnapCurves(vtkPolyData* curves, Core& core, std::string& error)
{
  const rap::SurfaceMesh& mesh = core.Surface.Mesh;
  vtkCellArray* lines = curves->GetLines();
  if (!lines || lines->GetNumberOfCells() == 0)
  {
    if (curves->GetNumberOfCells() > 0)
    {
      vtkWarningMacro("the constraint curves (port 1) have no lines; they are ignored");
    }
    return true;
  }
  if (!rap::CheckPointIds(curves, error))
  {
    return false;
  }
  vtkDataArray* edgeArray =
    vtkRAPArrays::FindInput(this, 2, curves, vtkRAPArrays::SURFACE_EDGE, error);
  vtkDataArray* weightArray =
    error.empty()
      ? vtkRAPArrays::FindInput(this, 3, curves, vtkRAPArrays::SURFACE_EDGE_WEIGHT, error)
      : nullptr;
  if (!error.empty())
  {
    return false;
  }
  const std::vector<rap::MeshLocation> locations = rap::ReadCurveLocations(curves,
    core.Surface,
    edgeArray ? edgeArray->GetName() : nullptr,
    weightArray ? weightArray->GetName() : nullptr);
  const double tolerance = this->CurveTolerance * mesh.BoundsDiagonal();
  // A point farther than this is an error anyway: the search stops there.
  CurveSampler sampler{ *core.Snap, locations, this->CurveTolerance, mesh.BoundsDiagonal(),
    tolerance, 2.0 * tolerance + mesh.BoundsDiagonal(), 0.5 * mesh.MeanEdgeLength() };
  auto it = vtk::TakeSmartPointer(lines->NewIterator());
  vtkIdType line = 0;
  std::vector<rap::Vec3> polyline;
  bool ok = true;
  for (it->GoToFirstCell(); ok && !it->IsDoneWithTraversal(); it->GoToNextCell(), ++line)
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    ok = sampler.ReadLine(curves, n, ids, line, polyline, error) &&
      sampler.SampleLine(polyline, ids, line, *core.Propagation, error);
  }
  this->NumberOfCurveSegments += sampler.Segments;
  this->NumberOfLocatedCurveSegments += sampler.LocatedSegments;
  return ok;
}

void vtkTensorFieldPropagate::FillOutput(vtkPolyData* input, const Core& core, vtkPolyData* output)
{
  const rap::FieldPropagation& field = *core.Propagation;
  const rap::PolyDataMesh& surface = core.Surface;
  const vtkIdType points = input->GetNumberOfPoints();
  output->ShallowCopy(input);

  vtkNew<vtkDoubleArray> tensors;
  tensors->SetName(this->FieldTensorArrayName.c_str());
  tensors->SetNumberOfComponents(9);
  tensors->SetNumberOfTuples(points);
  vtkNew<vtkDoubleArray> directions;
  directions->SetName(this->FieldDirectionArrayName.c_str());
  directions->SetNumberOfComponents(3);
  directions->SetNumberOfTuples(points);
  vtkNew<vtkDoubleArray> magnitudes;
  magnitudes->SetName(this->FieldMagnitudeArrayName.c_str());
  magnitudes->SetNumberOfTuples(points);
  vtkSMPTools::For(0, points, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      // One tuple per input point: welded points share a vertex, a split
      // point takes its first sheet's value, unused points get zeros.
      const int v = surface.VertexOfPoint(i);
      rap::Vec3 d = rap::Vec3::Zero();
      Eigen::Matrix3d t = Eigen::Matrix3d::Zero();
      if (v >= 0)
      {
        field.Decode(v, d, t);
      }
      directions->SetTypedTuple(i, d.data());
      for (int r = 0; r < 3; ++r)
      {
        for (int c = 0; c < 3; ++c)
        {
          tensors->SetTypedComponent(i, 3 * r + c, t(r, c));
        }
      }
      magnitudes->SetValue(i, v >= 0 ? field.Magnitude(v) : 0.0);
    }
  });
  output->GetPointData()->AddArray(tensors);
  output->GetPointData()->AddArray(directions);
  output->GetPointData()->AddArray(magnitudes);

  vtkNew<vtkIntArray> index;
  index->SetName(this->SingularityIndexArrayName.c_str());
  index->SetNumberOfTuples(input->GetNumberOfCells());
  index->FillValue(0);
  for (int f = 0; f < surface.Mesh.NumberOfFaces(); ++f)
  {
    const vtkIdType cell = surface.FaceCell[f];
    index->SetValue(cell, index->GetValue(cell) + field.FaceIndex(f));
  }
  output->GetCellData()->AddArray(index);
}

void vtkTensorFieldPropagate::SetCoreOptions(Core& core) const
{
  rap::FieldPropagation::Options& options = core.Propagation->GetOptions();
  options.Symmetry = this->Symmetry;
  options.Unconstrained = this->Fallback == FALLBACK_NONE
    ? rap::FieldPropagation::Fallback::None
    : (this->Fallback == FALLBACK_PRINCIPAL_CURVATURE ? rap::FieldPropagation::Fallback::Curvature
                                                      : rap::FieldPropagation::Fallback::Smoothest);
  options.SoftGuidance = this->SoftGuidance;
  options.ResolveZeroLines = this->ResolveZeroLines;
  options.SmoothingWeight = this->SmoothingWeight;
  options.Method = this->Solver == SOLVER_DIRECT
    ? rap::FieldPropagation::Solver::Direct
    : (this->Solver == SOLVER_MULTILEVEL ? rap::FieldPropagation::Solver::Multilevel
                                         : rap::FieldPropagation::Solver::Automatic);
  options.DirectMaximumSize = this->DirectSolverMaximumSize;
  options.Tolerance = this->SolverTolerance;
  options.MaximumIterations = this->MaximumIterations;
}

int vtkTensorFieldPropagate::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* curves = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->NumberOfConstrainedPoints = 0;
  this->NumberOfIterations = 0;
  this->NumberOfIntrinsicFlips = 0;
  this->NumberOfZeroLines = 0;
  this->NumberOfZeroLinePoints = 0;
  this->NumberOfCurveSegments = this->NumberOfLocatedCurveSegments = 0;
  this->CurveSeconds = this->SolveSeconds = 0.0;
  if (this->Symmetry != 1 && this->Symmetry != 2 && this->Symmetry != 4)
  {
    vtkErrorMacro(
      "Symmetry must be 1 (vectors), 2 (lines) or 4 (crosses), not " << this->Symmetry);
    return 0;
  }
  std::string error;
  this->MeshReused = false;
  this->SetProgressText("mesh");
  Core* kept = this->SurfaceCore(input, error);
  if (!kept)
  {
    vtkErrorMacro("bad surface: " << error);
    return 0;
  }
  Core& core = *kept;
  // A failed update must not leave a half-fed core for the next one.
  rap::KeptMeshGuard<vtkTensorFieldPropagate> release(this);
  // The input is repaired on every update, kept or not: say so each time.
  if (!core.BuildWarnings.empty())
  {
    vtkWarningMacro(<< core.BuildWarnings);
  }
  this->UpdateProgress(0.1);

  this->SetCoreOptions(core);

  if (!this->ReadInputArrays(input, core, error))
  {
    vtkErrorMacro("bad input array: " << error);
    return 0;
  }
  this->SetProgressText("curves");
  const auto curveStart = std::chrono::steady_clock::now();
  if (curves && !this->SnapCurves(curves, core, error))
  {
    vtkErrorMacro("bad constraint curves: " << error);
    return 0;
  }
  this->CurveSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - curveStart).count();
  this->UpdateProgress(0.2);

  this->SetProgressText("solve");
  core.Propagation->Progress = [this](
                                 double fraction) { this->UpdateProgress(0.2 + 0.7 * fraction); };
  if (!core.Propagation->Solve(error))
  {
    vtkErrorMacro("cannot propagate: " << error);
    return 0;
  }
  if (!core.Propagation->Warnings().empty())
  {
    vtkWarningMacro(<< core.Propagation->Warnings());
  }
  this->NumberOfConstrainedPoints = core.Propagation->GetStatistics().ConstrainedVertices;
  this->NumberOfIterations = core.Propagation->GetStatistics().Iterations;
  this->NumberOfIntrinsicFlips = core.Propagation->GetStatistics().IntrinsicFlips;
  this->NumberOfZeroLines = core.Propagation->GetStatistics().ZeroLines;
  this->NumberOfZeroLinePoints = core.Propagation->GetStatistics().ZeroLineVertices;
  const rap::FieldPropagation::Statistics& statistics = core.Propagation->GetStatistics();
  this->SolveSeconds =
    statistics.AssemblySeconds + statistics.SetupSeconds + statistics.SolveSeconds;
  this->SetProgressText("output");
  this->FillOutput(input, core, output);
  release.Keep();
  this->UpdateProgress(1.0);
  return 1;
}

void vtkTensorFieldPropagate::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* fallbacks[] = { "None", "Smoothest", "PrincipalCurvature" };
  static const char* solvers[] = { "Automatic", "Direct", "Multilevel" };
  os << indent << "Symmetry: " << this->Symmetry << "\n";
  os << indent << "Fallback: " << fallbacks[this->Fallback] << "\n";
  const char* mask = this->GetConstraintMaskArrayName();
  os << indent << "ConstraintMaskArrayName: " << (mask ? mask : "(none)") << "\n";
  os << indent << "ResolveZeroLines: " << (this->ResolveZeroLines ? "On" : "Off") << "\n";
  os << indent << "SoftGuidance: " << (this->SoftGuidance ? "On" : "Off") << "\n";
  os << indent << "SmoothingWeight: " << this->SmoothingWeight << "\n";
  os << indent << "CurveTolerance: " << this->CurveTolerance << "\n";
  os << indent << "Solver: " << solvers[this->Solver] << "\n";
  os << indent << "DirectSolverMaximumSize: " << this->DirectSolverMaximumSize << "\n";
  os << indent << "SolverTolerance: " << this->SolverTolerance << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "FieldTensorArrayName: " << this->FieldTensorArrayName << "\n";
  os << indent << "FieldDirectionArrayName: " << this->FieldDirectionArrayName << "\n";
  os << indent << "FieldMagnitudeArrayName: " << this->FieldMagnitudeArrayName << "\n";
  os << indent << "SingularityIndexArrayName: " << this->SingularityIndexArrayName << "\n";
  auto name = [](const char* n) { return n ? n : "(none)"; };
  os << indent << "SurfaceEdgeArrayName: " << name(this->GetSurfaceEdgeArrayName()) << "\n";
  os << indent << "SurfaceEdgeWeightArrayName: " << name(this->GetSurfaceEdgeWeightArrayName())
     << "\n";
  os << indent << "NumberOfConstrainedPoints: " << this->NumberOfConstrainedPoints << "\n";
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "NumberOfIntrinsicFlips: " << this->NumberOfIntrinsicFlips << "\n";
  os << indent << "NumberOfZeroLines: " << this->NumberOfZeroLines << "\n";
  os << indent << "NumberOfZeroLinePoints: " << this->NumberOfZeroLinePoints << "\n";
  os << indent << "CurveSeconds: " << this->CurveSeconds << "\n";
  os << indent << "SolveSeconds: " << this->SolveSeconds << "\n";
  os << indent << "ReuseMesh: " << (this->ReuseMesh ? "On" : "Off") << "\n";
  os << indent << "MeshReused: " << (this->MeshReused ? "On" : "Off") << "\n";
}
