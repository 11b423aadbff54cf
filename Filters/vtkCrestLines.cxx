#include "vtkCrestLines.h"

#include "vtkRAPArrays.h"
#include "rapArrayRanges.h"
#include "rapCrestLines.h"
#include "rapPolyData.h"
#include "rapPrincipalCurvatures.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkWindowedSincPolyDataFilter.h"

#include <algorithm>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkCrestLines);

namespace
{
// The curvature input arrays 0 to 5 (vtkPrincipalCurvatures' output).
const int kCurvatureInputs[6] = { vtkRAPArrays::MAX_CURVATURE,
  vtkRAPArrays::MIN_CURVATURE,
  vtkRAPArrays::MAX_CURVATURE_DIRECTION,
  vtkRAPArrays::MIN_CURVATURE_DIRECTION,
  vtkRAPArrays::MAX_CURVATURE_DERIVATIVE,
  vtkRAPArrays::MIN_CURVATURE_DERIVATIVE };

// Reads one input curvature array (checked by vtkRAPArrays::FindInput) into
// out (its components per tuple, contiguous), through the array's own type.
void ReadArray(vtkDataArray* array, double* out)
{
  rap::DispatchArray(array, [out](auto* typed) {
    const auto values = vtk::DataArrayValueRange(typed);
    std::copy(values.cbegin(), values.cend(), out);
  });
}

// Per-point curvatures as per-vertex ones on a repaired mesh (the same
// values at welded points and at every sheet of a split one).
rap::CurvatureField OnVertices(const rap::PolyDataMesh& mesh, const rap::CurvatureField& points)
{
  rap::CurvatureField vertices;
  vertices.MaxCurvature = mesh.ToVertices(points.MaxCurvature);
  vertices.MinCurvature = mesh.ToVertices(points.MinCurvature);
  vertices.MaxDirection = mesh.ToVertices(points.MaxDirection);
  vertices.MinDirection = mesh.ToVertices(points.MinDirection);
  vertices.MaxDerivative = mesh.ToVertices(points.MaxDerivative);
  vertices.MinDerivative = mesh.ToVertices(points.MinDerivative);
  return vertices;
}

/** The output arrays' names, in the order vtkCrestLines declares them. */
struct ArrayNames
{
  const char* Type;
  const char* Strength;
  const char* Length;
  const char* CurveId;
  const char* Tangent;
  const char* SurfaceEdge;
  const char* SurfaceEdgeWeight;
};

/**
 * The core's curves as polylines with their arrays: per point the tangent and
 * the mesh edge it lies on (ends as input point ids) with its weight; per line
 * the type, strength, length and curve id.
 */
void WriteCurves(const rap::CrestLines& core, const rap::PolyDataMesh& converted,
  const ArrayNames& names, vtkPolyData* output)
{
  const vtkIdType np = static_cast<vtkIdType>(core.Points().size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(np);
  vtkNew<vtkDoubleArray> tangents;
  tangents->SetName(names.Tangent);
  tangents->SetNumberOfComponents(3);
  tangents->SetNumberOfTuples(np);
  vtkNew<vtkIdTypeArray> edges;
  edges->SetName(names.SurfaceEdge);
  edges->SetNumberOfComponents(2);
  edges->SetNumberOfTuples(np);
  vtkNew<vtkDoubleArray> weights;
  weights->SetName(names.SurfaceEdgeWeight);
  weights->SetNumberOfTuples(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    points->SetPoint(i, core.Points()[i].data());
    tangents->SetTypedTuple(i, core.Tangents()[i].data());
    // The edge's ends as input point ids (a repaired mesh numbers its own vertices).
    const rap::CrestLines::Location& where = core.Locations()[i];
    const vtkIdType ids[2] = { converted.PointOfVertex(where.A), converted.PointOfVertex(where.B) };
    edges->SetTypedTuple(i, ids);
    weights->SetValue(i, where.Weight);
  }

  const vtkIdType nl = static_cast<vtkIdType>(core.Lines().size());
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> types;
  types->SetName(names.Type);
  types->SetNumberOfTuples(nl);
  vtkNew<vtkDoubleArray> strengths;
  strengths->SetName(names.Strength);
  strengths->SetNumberOfTuples(nl);
  vtkNew<vtkDoubleArray> lengths;
  lengths->SetName(names.Length);
  lengths->SetNumberOfTuples(nl);
  vtkNew<vtkIntArray> curveIds;
  curveIds->SetName(names.CurveId);
  curveIds->SetNumberOfTuples(nl);
  for (vtkIdType l = 0; l < nl; ++l)
  {
    const rap::CrestLines::Line& line = core.Lines()[l];
    lines->InsertNextCell(static_cast<vtkIdType>(line.PointIds.size()));
    for (int id : line.PointIds)
    {
      lines->InsertCellPoint(id);
    }
    types->SetValue(l, static_cast<int>(line.Type));
    strengths->SetValue(l, line.Strength);
    lengths->SetValue(l, line.Length);
    curveIds->SetValue(l, static_cast<int>(l));
  }

  output->SetPoints(points);
  output->SetLines(lines);
  output->GetPointData()->AddArray(tangents);
  output->GetPointData()->AddArray(edges);
  output->GetPointData()->AddArray(weights);
  output->GetCellData()->AddArray(types);
  output->GetCellData()->AddArray(strengths);
  output->GetCellData()->AddArray(lengths);
  output->GetCellData()->AddArray(curveIds);
}
}

vtkCrestLines::vtkCrestLines()
  : ExtractRidges(true)
  , ExtractValleys(true)
  , ExtractFeatureEdges(false)
  , FeatureAngle(30.0)
  , MinimumStrength(1.0)
  , MinimumLength(0.0)
  , SmoothingIterations(2)
  , Scale(0.0)
  , Smoothed(false)
  , TypeArrayName(nullptr)
  , StrengthArrayName(nullptr)
  , LengthArrayName(nullptr)
  , CurveIdArrayName(nullptr)
  , TangentArrayName(nullptr)
  , SurfaceEdgeArrayName(nullptr)
  , SurfaceEdgeWeightArrayName(nullptr)
  , ComputedCurvatures(false)
  , Curvatures(new rap::PrincipalCurvatures)
  , Crests(new rap::CrestLines)
{
  this->SetTypeArrayName(vtkRAPArrays::GetName(vtkRAPArrays::CREST_TYPE));
  this->SetStrengthArrayName(vtkRAPArrays::GetName(vtkRAPArrays::CREST_STRENGTH));
  this->SetLengthArrayName(vtkRAPArrays::GetName(vtkRAPArrays::CREST_LENGTH));
  this->SetCurveIdArrayName(vtkRAPArrays::GetName(vtkRAPArrays::CURVE_ID));
  this->SetTangentArrayName(vtkRAPArrays::GetName(vtkRAPArrays::CREST_TANGENT));
  this->SetSurfaceEdgeArrayName(vtkRAPArrays::GetName(vtkRAPArrays::SURFACE_EDGE));
  this->SetSurfaceEdgeWeightArrayName(vtkRAPArrays::GetName(vtkRAPArrays::SURFACE_EDGE_WEIGHT));
  for (int i = 0; i < 6; ++i)
  {
    vtkRAPArrays::SetInputArray(this, i, 0, kCurvatureInputs[i]);
  }
}

vtkCrestLines::~vtkCrestLines()
{
  this->SetTypeArrayName(nullptr);
  this->SetStrengthArrayName(nullptr);
  this->SetLengthArrayName(nullptr);
  this->SetCurveIdArrayName(nullptr);
  this->SetTangentArrayName(nullptr);
  this->SetSurfaceEdgeArrayName(nullptr);
  this->SetSurfaceEdgeWeightArrayName(nullptr);
}

void vtkCrestLines::SetModeToFeatureEdges()
{
  this->SetExtractRidges(false);
  this->SetExtractValleys(false);
  this->SetExtractFeatureEdges(true);
}

namespace
{
/**
 * converted's vertices low-pass filtered to bumps of about scale (world units)
 * with vtkWindowedSincPolyDataFilter. Its pass band is a normalised Laplacian
 * eigenvalue: a bump of width w on edges of length h sits near (h / w)^2, so
 * 5 (h / scale)^2 keeps bumps wider than about scale. A band that narrow
 * wants a filter of degree about scale / h, hence the iterations.
 */
std::vector<rap::Vec3> LowPass(const rap::PolyDataMesh& converted, double scale)
{
  const rap::SurfaceMesh& mesh = converted.Mesh;
  const double h = mesh.MeanEdgeLength();
  const int nv = mesh.NumberOfVertices();
  vtkSmartPointer<vtkPolyData> surface = converted.NewTrianglePolyData();
  vtkNew<vtkWindowedSincPolyDataFilter> smooth;
  smooth->SetInputData(surface);
  // Bumps of up to 70 edges: a narrower band than 0.001 is one the filter
  // cannot make in its 200 iterations ("no optimal offset").
  const double ratio = std::max(h / scale, 1.0 / 70.0);
  smooth->SetPassBand(std::min(0.1, 5.0 * ratio * ratio));
  smooth->SetNumberOfIterations(std::max(20, static_cast<int>(std::ceil(1.5 / ratio))));
  smooth->NormalizeCoordinatesOn(); // as the filter's documentation advises
  smooth->BoundarySmoothingOn();
  smooth->FeatureEdgeSmoothingOff();
  smooth->Update();
  std::vector<rap::Vec3> moved(nv);
  vtkPoints* out = smooth->GetOutput()->GetPoints();
  if (!out || out->GetNumberOfPoints() != nv)
  {
    return {};
  }
  for (int v = 0; v < nv; ++v)
  {
    out->GetPoint(v, moved[v].data());
  }
  return moved;
}

// The input's six curvature arrays (input arrays 0-5) into given, per mesh
// vertex of converted: present false (and given untouched) unless all six
// are there in the contract's shape; false with an error for a misshapen one
// or a value that is not finite.
bool ReadGivenCurvatures(vtkAlgorithm* self, vtkPolyData* input,
  const rap::PolyDataMesh& converted, rap::CurvatureField& given, bool& present, std::string& error)
{
  vtkDataArray* arrays[6];
  present = true;
  for (int i = 0; i < 6; ++i)
  {
    arrays[i] = vtkRAPArrays::FindInput(self, i, input, kCurvatureInputs[i], error);
    if (!error.empty())
    {
      return false;
    }
    present = present && arrays[i];
  }
  if (!present)
  {
    return true;
  }
  const vtkIdType n = input->GetNumberOfPoints();
  given.Resize(static_cast<int>(n));
  // std::vector<Vec3> is contiguous: three doubles per point.
  static_assert(sizeof(rap::Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
  double* out[6] = { given.MaxCurvature.data(),
    given.MinCurvature.data(),
    given.MaxDirection.data()->data(),
    given.MinDirection.data()->data(),
    given.MaxDerivative.data(),
    given.MinDerivative.data() };
  for (int i = 0; i < 6; ++i)
  {
    ReadArray(arrays[i], out[i]);
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (!std::isfinite(given.MaxCurvature[i]) || !std::isfinite(given.MinCurvature[i]) ||
      !given.MaxDirection[i].allFinite() || !given.MinDirection[i].allFinite() ||
      !std::isfinite(given.MaxDerivative[i]) || !std::isfinite(given.MinDerivative[i]))
    {
      error = "the input curvature arrays have a NaN or infinite value at point " +
        std::to_string(i);
      return false;
    }
  }
  if (!converted.KeepsPointIds())
  {
    given = OnVertices(converted, given); // a repaired mesh: values per vertex
  }
  return true;
}
}

int vtkCrestLines::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->ComputedCurvatures = false;
  this->Smoothed = false;
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return 1; // nothing in, nothing out
  }
  const ArrayNames names{ this->TypeArrayName, this->StrengthArrayName, this->LengthArrayName,
    this->CurveIdArrayName, this->TangentArrayName, this->SurfaceEdgeArrayName,
    this->SurfaceEdgeWeightArrayName };
  // Crest lines and curvatures need no vertex frames: the lighter Topology build.
  rap::PolyDataMesh converted;
  std::string error;
  if (!converted.BuildTopologyFor(input,
        { names.Type,
          names.Strength,
          names.Length,
          names.CurveId,
          names.Tangent,
          names.SurfaceEdge,
          names.SurfaceEdgeWeight },
        "extract crest lines",
        error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (!converted.Warnings().empty())
  {
    vtkWarningMacro(<< converted.Warnings());
  }
  this->UpdateProgress(0.2);

  // Curvatures: the input's arrays when all six are there, else our own.
  const bool crests = this->ExtractRidges || this->ExtractValleys;
  const rap::CurvatureField* field = nullptr;
  rap::CurvatureField given;
  rap::SurfaceMesh smoothed; // the copy of Scale, when there is one
  if (crests)
  {
    bool present = false;
    if (!ReadGivenCurvatures(this, input, converted, given, present, error))
    {
      vtkErrorMacro("vtkCrestLines: " << error);
      return 0;
    }
    if (present)
    {
      field = &given;
    }
    else
    {
      if (this->Scale > 2.0 * converted.Mesh.MeanEdgeLength())
      {
        std::vector<rap::Vec3> moved = LowPass(converted, this->Scale);
        if (!moved.empty())
        {
          smoothed = converted.Mesh;
          this->Smoothed = smoothed.MovePoints(std::move(moved));
        }
      }
      this->Curvatures->SetSmoothingIterations(this->SmoothingIterations);
      this->Curvatures->SetComputeDerivatives(true);
      this->Curvatures->Compute(this->Smoothed ? smoothed : converted.Mesh, rap::SMPFor,
        [this](double f) { this->UpdateProgress(0.2 + 0.6 * f); });
      field = &this->Curvatures->Field();
      this->ComputedCurvatures = true;
    }
  }
  this->UpdateProgress(0.8);

  rap::CrestLines::Options options;
  options.Ridges = this->ExtractRidges;
  options.Valleys = this->ExtractValleys;
  options.FeatureEdges = this->ExtractFeatureEdges;
  options.FeatureAngle = this->FeatureAngle;
  options.MinimumStrength = this->MinimumStrength;
  options.MinimumLength = this->MinimumLength;
  rap::CrestLines& core = *this->Crests;
  core.Extract(converted.Mesh, field, options, this->Smoothed ? &smoothed : nullptr);

  WriteCurves(core, converted, names, output);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkCrestLines::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto onOff = [](bool b) { return b ? "On" : "Off"; };
  auto name = [](const char* s) { return s ? s : "(none)"; };
  os << indent << "ExtractRidges: " << onOff(this->ExtractRidges) << "\n";
  os << indent << "ExtractValleys: " << onOff(this->ExtractValleys) << "\n";
  os << indent << "ExtractFeatureEdges: " << onOff(this->ExtractFeatureEdges) << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "MinimumStrength: " << this->MinimumStrength << "\n";
  os << indent << "MinimumLength: " << this->MinimumLength << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "Smoothed: " << onOff(this->Smoothed) << "\n";
  os << indent << "TypeArrayName: " << name(this->TypeArrayName) << "\n";
  os << indent << "StrengthArrayName: " << name(this->StrengthArrayName) << "\n";
  os << indent << "LengthArrayName: " << name(this->LengthArrayName) << "\n";
  os << indent << "CurveIdArrayName: " << name(this->CurveIdArrayName) << "\n";
  os << indent << "TangentArrayName: " << name(this->TangentArrayName) << "\n";
  os << indent << "SurfaceEdgeArrayName: " << name(this->SurfaceEdgeArrayName) << "\n";
  os << indent << "SurfaceEdgeWeightArrayName: " << name(this->SurfaceEdgeWeightArrayName)
     << "\n";
  os << indent << "ComputedCurvatures: " << onOff(this->ComputedCurvatures) << "\n";
}
