#include "vtkRAPOrient.h"

#include "rapOrientArrays.h"
#include "vtkRAPArrays.h"

#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkCellArray.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkRAPOrient);

// What depends on the surface alone: the repaired mesh, its quads and their
// diagonals, and the curve snapper; kept between updates while the input's
// points and cells stay the same (ReuseMesh).
struct vtkRAPOrient::Core
{
  rap::PolyDataMesh Surface;
  rap::QuadCount Count;
  std::vector<char> Diagonals;
  std::unique_ptr<rap::CurveSnap> Snap;
  rap::SurfaceKey Key; // what it was built from
};

namespace
{

const char* const kStepNames[] = { "mesh",
  "field",
  "curves",
  "orientation",
  "stripes",
  "coordinates",
  "flow regions",
  "arrays" };
constexpr int kSteps = static_cast<int>(sizeof(kStepNames) / sizeof(kStepNames[0]));

double SecondsSince(std::chrono::steady_clock::time_point& start)
{
  const auto now = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(now - start).count();
  start = now;
  return seconds;
}
// The tiling's options from the filter's settings (after UsedRAPSize is set).
rap::OrientedTiling::Options TilingOptions(
  vtkRAPOrient* self, int n, double turnUnits, bool quadCells, double meanEdgeLength)
{
  rap::OrientedTiling::Options options;
  options.Orient.Symmetry = n;
  options.Flow.BoundaryTurn = static_cast<int>(std::lround(turnUnits));
  // Regions and cuts at the scale of the tiles (defaults: no region smaller
  // than a tile or narrower than a third of one where joining keeps the
  // curves' turn, none smaller than a quarter of a tile or narrower than a
  // tenth at all); cuts kept 1.5 tiles off the curves, continuations traced
  // for up to 60 tiles.
  const double tile = quadCells ? 2.0 * meanEdgeLength : self->GetUsedRAPSize();
  options.Flow.MinimumRegionArea = self->GetMinimumRegionArea() * tile * tile;
  options.Flow.MinimumRegionWidth = self->GetMinimumRegionWidth() * tile;
  // Too small to show a pattern whatever it costs: a quarter of the
  // smallest region, a third of the narrowest.
  options.Flow.TinyRegionArea = 0.25 * options.Flow.MinimumRegionArea;
  options.Flow.TinyRegionWidth = options.Flow.MinimumRegionWidth / 3.0;
  options.Flow.CurveClearance = 1.5 * tile;
  options.Flow.NearCurveCost = 8.0;
  options.Flow.ContinuationLength = 60.0 * tile;
  options.FieldAligned = !quadCells;
  options.Stripes.Spacing = self->GetUsedRAPSize();
  options.Stripes.Iterations = self->GetStripeIterations();
  return options;
}

// The salient curves as mesh edges (rap::SnapCurves), their mesh locations
// read from input arrays 1 and 2 when the curves carry them; false with the
// reason in error.
bool CurveEdgesOf(vtkRAPOrient* self,
  const rap::PolyDataMesh& pmesh,
  const rap::CurveSnap& snap,
  const std::vector<char>& diagonals,
  vtkPolyData* curves,
  std::vector<signed char>& curveEdges,
  int& gaps,
  std::string& error)
{
  error.clear();
  vtkDataArray* edgeArray =
    curves ? vtkRAPArrays::FindInput(self, 1, curves, vtkRAPArrays::SURFACE_EDGE, error) : nullptr;
  vtkDataArray* weightArray = curves && error.empty()
    ? vtkRAPArrays::FindInput(self, 2, curves, vtkRAPArrays::SURFACE_EDGE_WEIGHT, error)
    : nullptr;
  if (!error.empty())
  {
    error = "the salient curves' " + error;
    return false;
  }
  return rap::SnapCurves(pmesh,
    curves,
    self->GetCurveTolerance(),
    edgeArray ? edgeArray->GetName() : nullptr,
    weightArray ? weightArray->GetName() : nullptr,
    curveEdges,
    gaps,
    error,
    &snap,
    &diagonals);
}

}

vtkRAPOrient::vtkRAPOrient()
  : Symmetry(2)
  , BoundaryTurn(180.0)
  , TilingMode(AUTOMATIC)
  , RAPSize(0.0)
  , UsedRAPSize(0.0)
  , CurveTolerance(0.01)
  , NumberOfDirections(36)
  , StripeIterations(4)
  , MinimumRegionArea(1.0)
  , MinimumRegionWidth(0.3)
  , DirectionArrayName(nullptr)
  , SignArrayName(nullptr)
  , RegionArrayName(nullptr)
  , CornerCoordinatesArrayName(nullptr)
  , SliceArrayName(nullptr)
  , SingularArrayName(nullptr)
  , MotionArrayName(nullptr)
  , NumberOfRegions(0)
  , NumberOfCutEdges(0)
  , CutLength(0.0)
  , ContinuationLength(0.0)
  , NumberOfMergedRegions(0)
  , NumberOfBranchFaces(0)
  , NumberOfSingularCells(0)
  , NumberOfFilledPoints(0)
  , BoundaryAgreement(1.0)
  , UsedQuadCells(false)
  , NumberOfCurveGaps(0)
  , StepSeconds{}
  , ReuseMesh(false)
  , MeshReused(false)
  , Tiling(new rap::OrientedTiling)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
  // Input arrays: 0 the field, 1 and 2 the curves' mesh locations.
  vtkRAPArrays::SetInputArray(this, 0, 0, vtkRAPArrays::FIELD_TENSOR);
  vtkRAPArrays::SetInputArray(this, 1, 1, vtkRAPArrays::SURFACE_EDGE);
  vtkRAPArrays::SetInputArray(this, 2, 1, vtkRAPArrays::SURFACE_EDGE_WEIGHT);
  this->SetDirectionArrayName(vtkRAPArrays::GetName(vtkRAPArrays::RAP_DIRECTION));
  this->SetSignArrayName(vtkRAPArrays::GetName(vtkRAPArrays::RAP_SIGN));
  this->SetRegionArrayName(vtkRAPArrays::GetName(vtkRAPArrays::REGION_ID));
  this->SetCornerCoordinatesArrayName(vtkRAPArrays::GetName(vtkRAPArrays::RAP_CORNER_COORDINATES));
  this->SetSliceArrayName(vtkRAPArrays::GetName(vtkRAPArrays::RAP_SLICE));
  this->SetSingularArrayName(vtkRAPArrays::GetName(vtkRAPArrays::RAP_SINGULAR));
  this->SetMotionArrayName(vtkRAPArrays::GetName(vtkRAPArrays::RAP_MOTION));
}

vtkRAPOrient::~vtkRAPOrient()
{
  this->SetDirectionArrayName(nullptr);
  this->SetSignArrayName(nullptr);
  this->SetRegionArrayName(nullptr);
  this->SetCornerCoordinatesArrayName(nullptr);
  this->SetSliceArrayName(nullptr);
  this->SetSingularArrayName(nullptr);
  this->SetMotionArrayName(nullptr);
}

void vtkRAPOrient::ReleaseCache()
{
  this->Cache.reset();
}

vtkRAPOrient::Core* vtkRAPOrient::SurfaceCore(vtkPolyData* input, std::string& error)
{
  return rap::KeptSurface(
    this->Cache, this->ReuseMesh, input, this->MeshReused, error, [input](Core& core) {
      core.Count = rap::CountQuads(
        input, input->GetNumberOfVerts() + input->GetNumberOfLines(), input->GetNumberOfCells());
      core.Diagonals = core.Surface.QuadDiagonals();
    });
}

void vtkRAPOrient::SetSurfaceEdgeArrayName(const char* name)
{
  vtkRAPArrays::SetInputArray(this, 1, 1, vtkRAPArrays::SURFACE_EDGE, name ? name : "");
}

const char* vtkRAPOrient::GetSurfaceEdgeArrayName()
{
  return vtkRAPArrays::GetInputArrayName(this, 1);
}

void vtkRAPOrient::SetSurfaceEdgeWeightArrayName(const char* name)
{
  vtkRAPArrays::SetInputArray(this, 2, 1, vtkRAPArrays::SURFACE_EDGE_WEIGHT, name ? name : "");
}

const char* vtkRAPOrient::GetSurfaceEdgeWeightArrayName()
{
  return vtkRAPArrays::GetInputArrayName(this, 2);
}

int vtkRAPOrient::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

vtkDataArray* vtkRAPOrient::FindField(
  vtkPolyData* input, vtkInformationVector** inputVector, std::string& error)
{
  vtkDataArray* field = this->GetInputArrayToProcess(0, inputVector);
  vtkInformation* fieldInfo = this->GetInputArrayInformation(0);
  const char* fieldName = fieldInfo && fieldInfo->Has(vtkDataObject::FIELD_NAME())
    ? fieldInfo->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  const std::string tensorName = vtkRAPArrays::GetName(vtkRAPArrays::FIELD_TENSOR);
  const char* directionName = vtkRAPArrays::GetName(vtkRAPArrays::FIELD_DIRECTION);
  const bool defaultField = fieldName && fieldName == tensorName;
  if (!field && defaultField)
  {
    field = input->GetPointData()->GetArray(directionName);
  }
  if (!field || input->GetPointData()->GetArray(field->GetName()) != field)
  {
    error = std::string("the surface has no point field array '") +
      (fieldName ? fieldName : "(none)") +
      (defaultField ? "' (nor '" + std::string(directionName) + "')" : std::string("'")) +
      "; point arrays: " + vtkRAPArrays::DescribeArrays(input, vtkDataObject::POINT);
    return nullptr;
  }
  return vtkRAPArrays::FindField(input, field->GetName(), -1, error);
}

void vtkRAPOrient::ClearResults()
{
  this->NumberOfRegions = this->NumberOfCutEdges = this->NumberOfBranchFaces = 0;
  this->NumberOfSingularCells = this->NumberOfFilledPoints = 0;
  this->CutLength = this->ContinuationLength = 0.0;
  this->NumberOfMergedRegions = 0;
  this->BoundaryAgreement = 1.0;
  this->UsedRAPSize = 0.0;
  this->UsedQuadCells = false;
  this->NumberOfCurveGaps = 0;
  std::fill(this->StepSeconds, this->StepSeconds + kSteps, 0.0);
}

bool vtkRAPOrient::CheckSettings(double& turnUnits)
{
  const int n = this->Symmetry;
  if (n != 1 && n != 2 && n != 4)
  {
    vtkErrorMacro("vtkRAPOrient: symmetry must be 1, 2 or 4, not " << n);
    return false;
  }
  // A vector field has no sign to choose: the turn only matters for lines and crosses.
  turnUnits = n == 1 ? 0.0 : this->BoundaryTurn * n / 360.0;
  if (!(std::abs(turnUnits - std::round(turnUnits)) < 1e-6))
  {
    vtkErrorMacro("vtkRAPOrient: the boundary turn " << this->BoundaryTurn
                                                     << " degrees is not a multiple of "
                                                     << 360.0 / n << " (symmetry " << n << ")");
    return false;
  }
  return true;
}

bool vtkRAPOrient::ChooseTiling(const rap::QuadCount& count, const rap::SurfaceMesh& mesh)
{
  const vtkIdType quads = count.Quads, polygons = count.Polygons;
  const double quadSide = count.MeanSide;
  const bool quadsAreRAPSized = this->RAPSize <= 0.0 ||
    (quadSide > this->RAPSize / 1.6 && quadSide < this->RAPSize * 1.6);
  const bool quadCells = this->TilingMode == QUAD_CELLS ||
    (this->TilingMode == AUTOMATIC && quads == polygons && quads > 0 && quadsAreRAPSized);
  if (quadCells && quads == 0)
  {
    vtkErrorMacro("vtkRAPOrient: quad-cell tiling was asked for, but the surface has no quads");
    return false;
  }
  this->UsedQuadCells = quadCells;
  this->UsedRAPSize = this->RAPSize > 0.0 ? this->RAPSize : mesh.BoundsDiagonal() / 40.0;
  return true;
}

bool vtkRAPOrient::PlaceCurves(
  Core& kept, vtkPolyData* curves, std::vector<signed char>& curveEdges)
{
  std::string error;
  const rap::PolyDataMesh& pmesh = kept.Surface;
  if (!CurveEdgesOf(this,
        pmesh,
        *kept.Snap,
        kept.Diagonals,
        curves,
        curveEdges,
        this->NumberOfCurveGaps,
        error))
  {
    vtkErrorMacro("vtkRAPOrient: " << error);
    return false;
  }
  if (!this->ReuseMesh)
  {
    // Not kept: the snapper (and its spatial index, where one was built)
    // goes now, not at the end, as when SnapCurves made its own.
    kept.Snap.reset();
  }
  if (this->NumberOfCurveGaps > 0)
  {
    vtkWarningMacro("vtkRAPOrient: the salient curves could not be followed along the mesh "
                    "edges at "
      << this->NumberOfCurveGaps << (this->NumberOfCurveGaps == 1 ? " place" : " places")
      << " (they jump between parts of the surface); they were split there");
  }
  return true;
}

void vtkRAPOrient::WriteOutputs(const Core& kept, vtkPolyData* input,
  const std::vector<signed char>& curveEdges, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* cutOutput = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* curveOutput = vtkPolyData::GetData(outputVector, 2);
  const rap::PolyDataMesh& pmesh = kept.Surface;
  const rap::OrientedTiling& tiling = *this->Tiling;
  const int n = this->Symmetry;
  const bool quadCells = this->UsedQuadCells;
  const rap::Orientation& orient = tiling.GetOrientation();
  const rap::FlowRegions& flow = tiling.GetFlowRegions();

  output->ShallowCopy(input);
  this->NumberOfSingularCells = rap::WriteTilingArrays(pmesh, tiling, n, quadCells,
    this->NumberOfDirections, kept.Count.MaxCorners,
    { this->DirectionArrayName, this->SignArrayName, this->RegionArrayName,
      this->CornerCoordinatesArrayName, this->SliceArrayName, this->SingularArrayName,
      this->MotionArrayName },
    input, output);

  this->ContinuationLength = rap::WriteCuts(flow, pmesh, n, input, cutOutput);
  rap::WriteCurveEdges(pmesh, curveEdges, input, curveOutput);

  this->NumberOfRegions = flow.NumberOfRegions();
  this->NumberOfCutEdges = static_cast<int>(flow.CutEdges().size());
  this->CutLength = flow.CutLength();
  this->NumberOfBranchFaces = orient.NumberOfBranchFaces();
  this->BoundaryAgreement = flow.CurveAgreement();
  this->NumberOfMergedRegions = flow.NumberOfMergedRegions();
  const std::string warnings = pmesh.Warnings();
  if (!warnings.empty())
  {
    vtkWarningMacro("vtkRAPOrient: " << warnings);
  }
}

int vtkRAPOrient::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* curves = vtkPolyData::GetData(inputVector[1]);
  for (int port = 0; port < 3; ++port)
  {
    vtkPolyData::GetData(outputVector, port)->Initialize();
  }
  this->ClearResults();
  auto clock = std::chrono::steady_clock::now();
  const int n = this->Symmetry;
  double turnUnits = 0.0;
  if (!this->CheckSettings(turnUnits))
  {
    return 0;
  }
  this->SetProgressText("mesh");
  this->UpdateProgress(0.0);
  std::string error;
  this->MeshReused = false;
  Core* kept = input ? this->SurfaceCore(input, error) : nullptr;
  if (!kept)
  {
    vtkErrorMacro("vtkRAPOrient: " << (input ? error : std::string("no input")));
    return 0;
  }
  // A failed update keeps nothing; with ReuseMesh off nothing is kept either.
  rap::KeptMeshGuard<vtkRAPOrient> release(this);
  const rap::PolyDataMesh& pmesh = kept->Surface;
  const rap::SurfaceMesh& mesh = pmesh.Mesh;
  this->StepSeconds[0] = SecondsSince(clock);

  // The field.
  vtkDataArray* field = this->FindField(input, inputVector, error);
  std::vector<rap::Vec3> representatives;
  if (!field ||
    !rap::ReadField(pmesh, field, n, representatives, this->NumberOfFilledPoints, error))
  {
    vtkErrorMacro("vtkRAPOrient: " << error);
    return 0;
  }
  this->StepSeconds[1] = SecondsSince(clock);

  // The curves.
  this->SetProgressText("curves");
  this->UpdateProgress(0.1);
  std::vector<signed char> curveEdges;
  if (!this->PlaceCurves(*kept, curves, curveEdges))
  {
    return 0;
  }
  this->StepSeconds[2] = SecondsSince(clock);

  // Quads or field-aligned, then the tiles.
  if (!this->ChooseTiling(kept->Count, mesh))
  {
    return 0;
  }
  this->SetProgressText("orient");
  this->UpdateProgress(0.2);
  const rap::OrientedTiling::Options options =
    TilingOptions(this, n, turnUnits, this->UsedQuadCells, mesh.MeanEdgeLength());
  rap::OrientedTiling& tiling = *this->Tiling;
  if (!tiling.Compute(mesh, representatives, curveEdges, options, error, rap::SMPFor))
  {
    vtkErrorMacro("vtkRAPOrient: " << error);
    return 0;
  }
  SecondsSince(clock);
  const double tilingSteps[] = { tiling.OrientSeconds, tiling.StripeSeconds,
    tiling.CoordinateSeconds, tiling.FlowSeconds };
  std::copy(tilingSteps, tilingSteps + 4, this->StepSeconds + 3);
  this->SetProgressText("arrays");
  this->UpdateProgress(0.9);
  this->WriteOutputs(*kept, input, curveEdges, outputVector);
  tiling.Release(); // all read: the later stages need not run beside it
  this->StepSeconds[7] = SecondsSince(clock);
  this->UpdateProgress(1.0);
  release.Keep();
  return 1;
}

int vtkRAPOrient::GetNumberOfSteps()
{
  return kSteps;
}

const char* vtkRAPOrient::GetStepName(int i)
{
  return i >= 0 && i < kSteps ? kStepNames[i] : nullptr;
}

double vtkRAPOrient::GetStepSeconds(int i) const
{
  return i >= 0 && i < kSteps ? this->StepSeconds[i] : 0.0;
}

void vtkRAPOrient::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto name = [](const char* s) { return s ? s : "(none)"; };
  static const char* const modes[] = { "AUTOMATIC", "QUAD_CELLS", "FIELD_ALIGNED" };
  os << indent << "Symmetry: " << this->Symmetry << "\n";
  os << indent << "BoundaryTurn: " << this->BoundaryTurn << " degrees\n";
  os << indent << "TilingMode: " << modes[this->TilingMode] << "\n";
  os << indent << "RAPSize: " << this->RAPSize << " (used " << this->UsedRAPSize << ")\n";
  os << indent << "CurveTolerance: " << this->CurveTolerance << "\n";
  os << indent << "NumberOfDirections: " << this->NumberOfDirections << "\n";
  os << indent << "StripeIterations: " << this->StripeIterations << "\n";
  os << indent << "MinimumRegionArea: " << this->MinimumRegionArea << " tiles\n";
  os << indent << "MinimumRegionWidth: " << this->MinimumRegionWidth << " tiles\n";
  os << indent << "DirectionArrayName: " << name(this->DirectionArrayName) << "\n";
  os << indent << "SignArrayName: " << name(this->SignArrayName) << "\n";
  os << indent << "RegionArrayName: " << name(this->RegionArrayName) << "\n";
  os << indent << "CornerCoordinatesArrayName: " << name(this->CornerCoordinatesArrayName) << "\n";
  os << indent << "SliceArrayName: " << name(this->SliceArrayName) << "\n";
  os << indent << "SingularArrayName: " << name(this->SingularArrayName) << "\n";
  os << indent << "MotionArrayName: " << name(this->MotionArrayName) << "\n";
  os << indent << "SurfaceEdgeArrayName: " << name(this->GetSurfaceEdgeArrayName()) << "\n";
  os << indent << "SurfaceEdgeWeightArrayName: " << name(this->GetSurfaceEdgeWeightArrayName())
     << "\n";
  os << indent << "NumberOfRegions: " << this->NumberOfRegions << "\n";
  os << indent << "NumberOfCutEdges: " << this->NumberOfCutEdges << "\n";
  os << indent << "CutLength: " << this->CutLength << "\n";
  os << indent << "ContinuationLength: " << this->ContinuationLength << "\n";
  os << indent << "NumberOfMergedRegions: " << this->NumberOfMergedRegions << "\n";
  os << indent << "NumberOfBranchFaces: " << this->NumberOfBranchFaces << "\n";
  os << indent << "NumberOfSingularCells: " << this->NumberOfSingularCells << "\n";
  os << indent << "NumberOfFilledPoints: " << this->NumberOfFilledPoints << "\n";
  os << indent << "BoundaryAgreement: " << this->BoundaryAgreement << "\n";
  os << indent << "UsedQuadCells: " << this->UsedQuadCells << "\n";
  os << indent << "NumberOfCurveGaps: " << this->NumberOfCurveGaps << "\n";
  os << indent << "ReuseMesh: " << (this->ReuseMesh ? "On" : "Off") << "\n";
  os << indent << "MeshReused: " << (this->MeshReused ? "On" : "Off") << "\n";
}
