#include "vtkRAPMapper.h"

#include "vtkRAPArrays.h"
#include "vtkRAPPatternSource.h"

#include "rapPointNormals.h"
#include "rapPolyData.h"
#include "rapTileVertices.h"

#include "vtkActor.h"
#include "vtkArrayDispatch.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkHardwareSelector.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

vtkStandardNewMacro(vtkRAPMapper);

namespace {
// The names under which the render data carries the input's ids for
// hardware selection (as in ProcessSelectorPixelBuffers).
const char* const kInputCellIds = "vtkRAPInputCellId";
const char* const kInputPointIds = "vtkRAPInputPointId";

// GLSL declarations for the RAP colour.
const char* const kFragmentDeclarations = R"(
in vec3 rapCoordVSOutput;
uniform sampler2D rapPatterns;
uniform int rapHavePatterns;
uniform float rapScale;
uniform vec2 rapTileSize;
uniform float rapAtlasColumns;
uniform vec2 rapAtlasSize;
uniform float rapFloor;
uniform float rapGoochAngle;
uniform vec3 rapNeutral;
)";

// GLSL for the CIELAB Gooch rotation, compiled in only for GOOCH shading
// (software rasterisers run both sides of a branch).
const char* const kGoochFunctions = R"(
vec3 rapToLinear(vec3 c)
{
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(0.04045, c));
}
vec3 rapToSRGB(vec3 c)
{
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}
const vec3 rapWhite = vec3(0.95047, 1.0, 1.08883);
float rapLabF(float t)
{
  return t > 216.0 / 24389.0 ? pow(t, 1.0 / 3.0) : (24389.0 / 27.0 * t + 16.0) / 116.0;
}
float rapLabFInv(float f)
{
  float f3 = f * f * f;
  return f3 > 216.0 / 24389.0 ? f3 : (116.0 * f - 16.0) * 27.0 / 24389.0;
}
vec3 rapRGBToLab(vec3 srgb)
{
  vec3 l = rapToLinear(srgb);
  vec3 xyz = mat3(0.4124, 0.2126, 0.0193, 0.3576, 0.7152, 0.1192, 0.1805, 0.0722, 0.9505) * l;
  vec3 f = vec3(rapLabF(xyz.x / rapWhite.x), rapLabF(xyz.y / rapWhite.y), rapLabF(xyz.z / rapWhite.z));
  return vec3(116.0 * f.y - 16.0, 500.0 * (f.x - f.y), 200.0 * (f.y - f.z));
}
vec3 rapLabToLinear(vec3 lab)
{
  float fy = (lab.x + 16.0) / 116.0;
  vec3 xyz = rapWhite * vec3(rapLabFInv(fy + lab.y / 500.0), rapLabFInv(fy), rapLabFInv(fy - lab.z / 200.0));
  return mat3(3.2406, -0.9689, 0.0557, -1.5372, 1.8758, -0.2040, -0.4986, 0.0415, 1.0570) * xyz;
}
vec3 rapGooch(vec3 srgb, float turn)
{
  vec3 lab = rapRGBToLab(srgb);
  float c = cos(turn), s = sin(turn);
  vec2 ab = vec2(c * lab.y - s * lab.z, s * lab.y + c * lab.z);
  // Keep L* and the new hue; shrink chroma until the colour is inside the gamut.
  float lo = 0.0, hi = 1.0;
  vec3 lin = rapLabToLinear(vec3(lab.x, ab));
  if (any(lessThan(lin, vec3(0.0))) || any(greaterThan(lin, vec3(1.0))))
  {
    for (int i = 0; i < 12; ++i)
    {
      float mid = 0.5 * (lo + hi);
      vec3 m = rapLabToLinear(vec3(lab.x, mid * ab));
      if (any(lessThan(m, vec3(0.0))) || any(greaterThan(m, vec3(1.0)))) { hi = mid; } else { lo = mid; }
    }
    lin = rapLabToLinear(vec3(lab.x, lo * ab));
  }
  return rapToSRGB(lin);
}
)";
}

namespace {
// The contract's array, default association and what the messages call it,
// per input array index (vtkRAPMapper::InputArrays).
struct InputArraySpec
{
  int Array;
  int Association;
  const char* What;
};
const InputArraySpec kInputArrays[vtkRAPMapper::NUMBER_OF_INPUT_ARRAYS] = {
  { vtkRAPArrays::RAP_CORNER_COORDINATES,
    vtkDataObject::FIELD_ASSOCIATION_CELLS,
    "corner coordinate" },
  { vtkRAPArrays::RAP_SLICE, vtkDataObject::FIELD_ASSOCIATION_CELLS, "slice" },
  { vtkRAPArrays::RAP_DIRECTION, vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS, "direction" },
  { vtkRAPArrays::RAP_SIGN, vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS, "sign" },
  { vtkRAPArrays::RAP_SINGULAR, vtkDataObject::FIELD_ASSOCIATION_CELLS, "singular flag" },
};
}

vtkRAPMapper::vtkRAPMapper()
  : PatternScale(1.0)
  , CurrentLevel(0)
  , ShadingMode(PHONG)
  , ShadingFloor(0.55)
  , GoochAngle(35.0)
  , TileObjectSize(0.0)
  , LastBadPatterns(nullptr)
  , PatternSlices(0)
{
  this->SetNumberOfInputPorts(2);
  for (int i = 0; i < NUMBER_OF_INPUT_ARRAYS; ++i)
  {
    this->SetInputArrayToProcess(
      i, 0, 0, kInputArrays[i].Association, vtkRAPArrays::GetName(kInputArrays[i].Array));
  }
  this->ScreenSizeRange[0] = this->ScreenSizeRange[1] = 0.0;
  this->NeutralColor[0] = this->NeutralColor[1] = this->NeutralColor[2] = 0.5;
  this->ScalarVisibilityOff();
  this->MapDataArrayToVertexAttribute(
    "rapCoordMC", "RAPCoordinate", vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
}

vtkRAPMapper::~vtkRAPMapper() = default;

const char* vtkRAPMapper::GetInputArrayName(int index)
{
  vtkInformation* info = this->GetInputArrayInformation(index);
  const char* name = info && info->Has(vtkDataObject::FIELD_NAME())
                       ? info->Get(vtkDataObject::FIELD_NAME())
                       : nullptr;
  return name && *name ? name : nullptr;
}

int vtkRAPMapper::GetInputArrayAssociation(int index)
{
  vtkInformation* info = this->GetInputArrayInformation(index);
  return info && info->Has(vtkDataObject::FIELD_ASSOCIATION())
           ? info->Get(vtkDataObject::FIELD_ASSOCIATION())
           : kInputArrays[index].Association;
}

#define vtkRAPMapperArrayName(Name, Index)                                                         \
  void vtkRAPMapper::Set##Name##ArrayName(const char* name)                                        \
  {                                                                                                \
    const char* old = this->GetInputArrayName(Index);                                              \
    name = name ? name : "";                                                                       \
    if (std::strcmp(old ? old : "", name) == 0)                                                    \
    {                                                                                              \
      return;                                                                                      \
    }                                                                                              \
    this->SetInputArrayToProcess(Index, 0, 0, kInputArrays[Index].Association, name);              \
  }                                                                                                \
  const char* vtkRAPMapper::Get##Name##ArrayName()                                                 \
  {                                                                                                \
    return this->GetInputArrayName(Index);                                                         \
  }
vtkRAPMapperArrayName(CornerCoordinates, CORNER_COORDINATES_ARRAY);
vtkRAPMapperArrayName(Slice, SLICE_ARRAY);
vtkRAPMapperArrayName(Direction, DIRECTION_ARRAY);
vtkRAPMapperArrayName(Sign, SIGN_ARRAY);
vtkRAPMapperArrayName(Singular, SINGULAR_ARRAY);
#undef vtkRAPMapperArrayName

int vtkRAPMapper::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

void vtkRAPMapper::SetPatternConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkRAPMapper::SetPatternData(vtkImageData* patterns)
{
  this->SetInputDataInternal(1, patterns);
}

vtkRAPPatternSource* vtkRAPMapper::GetDefaultPatternSource()
{
  return this->DefaultPatterns;
}

vtkIdType vtkRAPMapper::GetNumberOfRenderedPoints()
{
  return this->RenderData->GetNumberOfPoints();
}

vtkIdType vtkRAPMapper::GetNumberOfRenderedTriangles()
{
  return this->RenderData->GetNumberOfPolys();
}

namespace {
// Copies the first comps components of every tuple of a into storage, as T:
// array ranges, with a fast path for float and double arrays and the generic
// one for the others.
template<typename T>
struct CopyTuples
{
  std::vector<T>& Storage;
  int Comps;

  template<typename ArrayT>
  void operator()(ArrayT* a) const
  {
    const auto tuples = vtk::DataArrayTupleRange(a);
    this->Storage.resize(static_cast<size_t>(tuples.size()) * this->Comps);
    T* out = this->Storage.data();
    for (const auto tuple : tuples)
    {
      for (int c = 0; c < this->Comps; ++c)
      {
        *out++ = static_cast<T>(tuple[c]);
      }
    }
  }
};

// The first comps components of a's tuples as contiguous T values: a's own
// memory when it is an array of T with comps components, else a copy in
// storage; nullptr for no array.
template<typename T>
const T* ContiguousValues(vtkDataArray* a, int comps, std::vector<T>& storage)
{
  if (!a)
  {
    return nullptr;
  }
  if (auto* same = vtkAOSDataArrayTemplate<T>::FastDownCast(a))
  {
    if (a->GetNumberOfComponents() == comps)
    {
      return same->GetPointer(0);
    }
  }
  CopyTuples<T> copy{ storage, comps };
  if (!vtkArrayDispatch::DispatchByValueType<vtkArrayDispatch::Reals>::Execute(a, copy))
  {
    copy(a);
  }
  return storage.data();
}

// The input's arrays as the tile-vertex builder reads them (storage holds
// what had to be copied).
struct RenderArrays
{
  rap::TileVertexInput Input;
  vtkSmartPointer<vtkPolyData> ComputedNormals; // owns the normals when they are computed
  std::vector<double> Points, Corners, TCoords, Slice, Direction, Sign, Singular;
  std::vector<float> Normals;
};

// The old messages' wording for an array that vtkRAPArrays::Find refused:
// its components, else its length (rap::CheckArrayLength).
std::string DescribeBadArray(vtkPolyData* input,
  vtkDataArray* a,
  int array,
  const char* what,
  int association,
  const char* name)
{
  const int comps = a->GetNumberOfComponents();
  const int lo = vtkRAPArrays::GetMinimumNumberOfComponents(array);
  const int hi = vtkRAPArrays::GetMaximumNumberOfComponents(array);
  if (comps < lo || comps > hi || (array == vtkRAPArrays::RAP_CORNER_COORDINATES && comps % 2))
  {
    return std::string(what) + " array '" + name + "' has " + std::to_string(comps) +
           " components; expected " +
           (array == vtkRAPArrays::RAP_CORNER_COORDINATES ? "(s, t) pairs"
             : lo == hi                                   ? std::to_string(lo)
                        : std::to_string(lo) + " to " + std::to_string(hi));
  }
  std::string error;
  rap::CheckArrayLength(a, input, association, error);
  return std::string(what) + " " + error;
}

// The array in one association, checked with the contract's shape: through
// vtkRAPArrays::Find in the contract's own association; in the other (cell
// directions and signs) with the same component limits and one tuple per
// cell. An array of the wrong shape is reported on self and left out.
vtkDataArray* FindIn(vtkRAPMapper* self,
  vtkPolyData* input,
  int array,
  const char* what,
  const char* name,
  int association)
{
  vtkDataSetAttributes* attributes = association == vtkDataObject::POINT
                                       ? static_cast<vtkDataSetAttributes*>(input->GetPointData())
                                       : input->GetCellData();
  vtkDataArray* raw = attributes->GetArray(name);
  if (!raw)
  {
    return nullptr;
  }
  std::string error;
  vtkDataArray* a = nullptr;
  if (association == vtkRAPArrays::GetAssociation(array))
  {
    a = vtkRAPArrays::Find(input, array, name, error);
  }
  else
  {
    const int comps = raw->GetNumberOfComponents();
    const bool ok = comps >= vtkRAPArrays::GetMinimumNumberOfComponents(array) &&
                    comps <= vtkRAPArrays::GetMaximumNumberOfComponents(array) &&
                    raw->GetNumberOfTuples() == input->GetNumberOfCells();
    a = ok ? raw : nullptr;
  }
  if (!a)
  {
    vtkErrorWithObjectMacro(self,
      "vtkRAPMapper: " << DescribeBadArray(input, raw, array, what, association, name)
                       << ". Ignoring it.");
  }
  return a;
}

// Input array index of self (see vtkRAPMapper::InputArrays): the name and
// association chosen with SetInputArrayToProcess; onPoints tells where it was.
vtkDataArray* FindInputArray(vtkRAPMapper* self,
  vtkPolyData* input,
  int index,
  const char* name,
  int association,
  bool& onPoints)
{
  onPoints = false;
  if (!name || !*name)
  {
    return nullptr;
  }
  const InputArraySpec& spec = kInputArrays[index];
  const bool points = association == vtkDataObject::FIELD_ASSOCIATION_POINTS ||
                      association == vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS;
  const bool cells = association == vtkDataObject::FIELD_ASSOCIATION_CELLS ||
                     association == vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS;
  // Coordinates, slices and singular flags live on cells only.
  const bool pointsAllowed = spec.Association != vtkDataObject::FIELD_ASSOCIATION_CELLS;
  if (points && pointsAllowed && input->GetPointData()->GetArray(name))
  {
    onPoints = true;
    return FindIn(self, input, spec.Array, spec.What, name, vtkDataObject::POINT);
  }
  return cells || !pointsAllowed
           ? FindIn(self, input, spec.Array, spec.What, name, vtkDataObject::CELL)
           : nullptr;
}

// The point texture coordinates if they are usable as RAP coordinates.
vtkDataArray* FindTCoords(vtkRAPMapper* self, vtkPolyData* input)
{
  vtkDataArray* tcoords = input->GetPointData()->GetTCoords();
  std::string error;
  if (tcoords && tcoords->GetNumberOfComponents() < 2)
  {
    vtkErrorWithObjectMacro(self,
      "vtkRAPMapper: the texture coordinates have "
        << tcoords->GetNumberOfComponents()
        << " component; RAP coordinates need 2. Ignoring them.");
    return nullptr;
  }
  if (tcoords && !rap::CheckArrayLength(tcoords, input, vtkDataObject::POINT, error))
  {
    vtkErrorWithObjectMacro(
      self, "vtkRAPMapper: texture coordinates: " << error << ". Ignoring them.");
    return nullptr;
  }
  return tcoords;
}

// The arrays BuildRenderData uses, as contiguous values (false: no normals).
bool FindRenderArrays(vtkRAPMapper* self,
  vtkPolyData* input,
  const std::vector<std::string>& names,
  const std::vector<int>& associations,
  int slices,
  RenderArrays& arrays)
{
  rap::TileVertexInput& in = arrays.Input;
  bool onPoints = false;
  auto find = [&](int index) {
    return FindInputArray(self, input, index, names[index].c_str(), associations[index], onPoints);
  };
  vtkDataArray* corners = find(vtkRAPMapper::CORNER_COORDINATES_ARRAY);
  in.CornerComponents = corners ? corners->GetNumberOfComponents() : 0;
  in.Corners = ContiguousValues(corners, in.CornerComponents, arrays.Corners);
  in.TCoords = ContiguousValues(FindTCoords(self, input), 2, arrays.TCoords);
  in.Slice = ContiguousValues(find(vtkRAPMapper::SLICE_ARRAY), 1, arrays.Slice);
  in.Direction = ContiguousValues(find(vtkRAPMapper::DIRECTION_ARRAY), 3, arrays.Direction);
  in.DirectionOnPoints = onPoints;
  in.Sign = ContiguousValues(find(vtkRAPMapper::SIGN_ARRAY), 1, arrays.Sign);
  in.SignOnPoints = onPoints;
  in.Singular = ContiguousValues(find(vtkRAPMapper::SINGULAR_ARRAY), 1, arrays.Singular);
  // The input's point normals, or smooth ones computed on the input
  // topology (no splitting, no reordering: cell corners keep their order).
  vtkDataArray* normals = rap::PointNormals(input, arrays.ComputedNormals);
  if (!normals)
  {
    return false;
  }
  in.Normals = ContiguousValues(normals, 3, arrays.Normals);
  in.Points = ContiguousValues(input->GetPoints()->GetData(), 3, arrays.Points);
  in.NumberOfPoints = input->GetNumberOfPoints();
  in.Slices = std::max(slices, 1);
  return true;
}
}

namespace {
// The polygons and strips of input into builder, with their input cell ids.
void AddCells(vtkPolyData* input, rap::TileVertexBuilder& builder)
{
  const vtkIdType polyOffset = input->GetNumberOfVerts() + input->GetNumberOfLines();
  const vtkIdType numPolys = input->GetNumberOfPolys();
  vtkIdType npts;
  const vtkIdType* pts;
  vtkIdType index = 0;
  auto iter = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++index)
  {
    iter->GetCurrentCell(npts, pts);
    builder.AddPolygon(polyOffset + index, npts, pts);
  }
  iter = vtk::TakeSmartPointer(input->GetStrips()->NewIterator());
  index = 0;
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++index)
  {
    iter->GetCurrentCell(npts, pts);
    builder.AddStrip(polyOffset + numPolys + index, npts, pts);
  }
}

// The ids the render data reports to hardware selection: ids[k] of the
// input, or the input's vtkIdTypeArray idArray (if named and present) there.
vtkSmartPointer<vtkIdTypeArray> SelectionIds(const std::vector<vtkIdType>& ids,
  vtkDataSetAttributes* data,
  const char* idArray,
  const char* name)
{
  auto out = vtkSmartPointer<vtkIdTypeArray>::New();
  out->SetName(name);
  out->SetNumberOfValues(static_cast<vtkIdType>(ids.size()));
  vtkIdTypeArray* user =
    idArray ? vtkArrayDownCast<vtkIdTypeArray>(data->GetArray(idArray)) : nullptr;
  for (size_t i = 0; i < ids.size(); ++i)
  {
    out->SetValue(static_cast<vtkIdType>(i), user ? user->GetValue(ids[i]) : ids[i]);
  }
  return out;
}

// A typed VTK array holding values (copied).
template<typename ArrayT, typename T>
vtkSmartPointer<ArrayT> ArrayOf(const std::vector<T>& values, int comps, const char* name)
{
  auto a = vtkSmartPointer<ArrayT>::New();
  a->SetName(name);
  a->SetNumberOfComponents(comps);
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size() / comps));
  std::copy(values.begin(), values.end(), a->GetPointer(0));
  return a;
}
}

void vtkRAPMapper::BuildRenderData(vtkPolyData* input)
{
  this->RenderData->Initialize();
  this->RenderDataTime.Modified();
  this->TileObjectSize = 0.0;

  const vtkIdType numPolys = input->GetNumberOfPolys(), numStrips = input->GetNumberOfStrips();
  if (!input->GetPoints() || input->GetNumberOfPoints() == 0 || numPolys + numStrips == 0)
  {
    vtkErrorMacro("vtkRAPMapper: the input has no polygons to texture ("
                  << input->GetNumberOfPoints() << " points, " << input->GetNumberOfCells()
                  << " cells, none of them polygons or triangle strips)");
    return;
  }
  std::string error;
  if (!rap::CheckPointIds(input, error))
  {
    vtkErrorMacro("vtkRAPMapper: " << error << "; nothing is drawn");
    return;
  }
  std::vector<std::string> names;
  std::vector<int> associations;
  for (int i = 0; i < NUMBER_OF_INPUT_ARRAYS; ++i)
  {
    const char* name = this->GetInputArrayName(i);
    names.emplace_back(name ? name : "");
    associations.push_back(this->GetInputArrayAssociation(i));
  }
  RenderArrays arrays;
  if (!FindRenderArrays(this, input, names, associations, this->PatternSlices, arrays))
  {
    vtkErrorMacro("vtkRAPMapper: no normals could be computed; nothing is drawn");
    return;
  }
  const vtkIdType corners = input->GetPolys()->GetNumberOfConnectivityIds() +
                            3 * input->GetStrips()->GetNumberOfConnectivityIds();
  rap::TileVertexBuilder builder(arrays.Input, corners);
  AddCells(input, builder);
  const rap::TileVertices tiles = builder.Finish();
  if (tiles.WithoutCoordinates > 0)
  {
    vtkErrorMacro(
      "vtkRAPMapper: "
      << tiles.WithoutCoordinates << " of " << numPolys + numStrips
      << " polygons have no RAP coordinates (no cell array '" << names[CORNER_COORDINATES_ARRAY]
      << "', no texture coordinates, and they are not quads); they get the neutral colour. "
         "vtkRAPOrient computes coordinates for triangle meshes.");
  }
  this->TileObjectSize = tiles.TileObjectSize;

  vtkNew<vtkPoints> points;
  points->SetData(ArrayOf<vtkDoubleArray>(tiles.Points, 3, nullptr));
  vtkNew<vtkCellArray> triangles;
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(tiles.InputCell.size()) + 1);
  for (vtkIdType i = 0; i < offsets->GetNumberOfValues(); ++i)
  {
    offsets->SetValue(i, 3 * i);
  }
  triangles->SetData(offsets, ArrayOf<vtkIdTypeArray>(tiles.Triangles, 1, nullptr));
  this->RenderData->SetPoints(points);
  this->RenderData->SetPolys(triangles);
  vtkPointData* pd = this->RenderData->GetPointData();
  pd->SetNormals(ArrayOf<vtkFloatArray>(tiles.Normals, 3, "Normals"));
  pd->AddArray(ArrayOf<vtkFloatArray>(tiles.Coordinates, 3, "RAPCoordinate"));
  pd->AddArray(
    SelectionIds(tiles.InputPoint, input->GetPointData(), this->PointIdArrayName, kInputPointIds));
  this->RenderData->GetCellData()->AddArray(
    SelectionIds(tiles.InputCell, input->GetCellData(), this->CellIdArrayName, kInputCellIds));
}

bool vtkRAPMapper::UpdateRenderData(vtkPolyData* input)
{
  // Rebuild only when the input or what the render data depends on changed
  // (not for shading or screen-size settings, which are uniforms).
  std::string key;
  for (int i = 0; i < NUMBER_OF_INPUT_ARRAYS; ++i)
  {
    const char* name = this->GetInputArrayName(i);
    key += std::string(name ? name : "") + '\n' + std::to_string(this->GetInputArrayAssociation(i));
  }
  for (const char* name : { this->PointIdArrayName, this->CellIdArrayName })
  {
    key += '\n' + std::string(name ? name : "");
  }
  key += '\n' + std::to_string(this->PatternSlices);
  if (this->RenderDataTime < input->GetMTime() || key != this->RenderDataKey)
  {
    this->BuildRenderData(input);
    this->RenderDataKey = key;
  }
  return this->RenderData->GetNumberOfPolys() > 0;
}

vtkImageData* vtkRAPMapper::UpdatePatterns()
{
  vtkImageData* image = nullptr;
  if (this->GetNumberOfInputConnections(1) > 0)
  {
    this->GetInputAlgorithm(1, 0)->Update();
    image = vtkImageData::SafeDownCast(this->GetInputDataObject(1, 0));
  }
  else
  {
    this->DefaultPatterns->Update();
    image = this->DefaultPatterns->GetOutput();
  }
  vtkDataArray* texels = image ? image->GetPointData()->GetScalars() : nullptr;
  int dims[3] = { 0, 0, 0 };
  if (image)
  {
    image->GetDimensions(dims);
  }
  if (!texels || dims[0] < 2 || dims[1] < 2 || dims[2] < 1 ||
      texels->GetDataType() != VTK_UNSIGNED_CHAR ||
      (texels->GetNumberOfComponents() != 3 && texels->GetNumberOfComponents() != 4))
  {
    if (this->LastBadPatterns != image)
    {
      vtkErrorMacro("vtkRAPMapper: the pattern input must be a 3D image of unsigned char RGB or "
                    "RGBA scalars, one slice per direction; rendering without patterns");
      this->LastBadPatterns = image;
    }
    this->PatternSlices = 0;
    return nullptr;
  }
  this->LastBadPatterns = nullptr;
  this->PatternSlices = dims[2];
  return image;
}

double vtkRAPMapper::EstimateTileScreenSize(vtkRenderer* ren, vtkActor* actor)
{
  vtkCamera* cam = ren ? ren->GetActiveCamera() : nullptr;
  if (!cam || !(this->TileObjectSize > 0.0))
  {
    return 0.0;
  }
  double bounds[6];
  if (actor)
  {
    actor->GetBounds(bounds);
  }
  else
  {
    this->GetBounds(bounds);
  }
  double scale = 1.0;
  if (actor)
  {
    vtkMatrix4x4* m = actor->GetMatrix();
    double det = 0.0;
    const double(*e)[4] = m->Element;
    det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
          e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
          e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    scale = std::cbrt(std::abs(det));
  }
  const int* size = ren->GetSize();
  double pixelsPerUnit = 0.0;
  if (cam->GetParallelProjection())
  {
    pixelsPerUnit = size[1] / (2.0 * cam->GetParallelScale());
  }
  else
  {
    const double* pos = cam->GetPosition();
    const double* dop = cam->GetDirectionOfProjection();
    const double centre[3] = {
      0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5])
    };
    const double depth =
      (centre[0] - pos[0]) * dop[0] + (centre[1] - pos[1]) * dop[1] + (centre[2] - pos[2]) * dop[2];
    if (!(depth > 0.0))
    {
      return 0.0;
    }
    pixelsPerUnit =
      size[1] / (2.0 * depth * std::tan(0.5 * cam->GetViewAngle() * vtkMath::Pi() / 180.0));
  }
  return this->TileObjectSize * scale / this->PatternScale * pixelsPerUnit;
}

int vtkRAPMapper::ChooseLevel(vtkRenderer* ren, vtkActor* actor)
{
  int level = 0;
  if (this->ScreenSizeRange[0] > 0.0)
  {
    const double lo = this->ScreenSizeRange[0];
    const double hi = std::max(this->ScreenSizeRange[1], 2.0 * lo);
    double pixels = this->EstimateTileScreenSize(ren, actor);
    // Only finer levels nest inside the coordinates' own tiles.
    while (pixels > hi && level < 20)
    {
      pixels *= 0.5;
      ++level;
    }
  }
  return level;
}

// vtkOpenGLPolyDataMapper::RenderPiece updates the input (unless Static)
// and calls these three: from RenderPieceStart on, every pass (buffers,
// shaders, selection) sees the render data as CurrentInput.
void vtkRAPMapper::RenderPieceStart(vtkRenderer* ren, vtkActor* actor)
{
  vtkImageData* patterns = this->UpdatePatterns();
  this->SkipDraw = !this->UpdateRenderData(this->CurrentInput);
  if (this->SkipDraw)
  {
    return;
  }
  this->CurrentLevel = this->ChooseLevel(ren, actor);
  this->UploadPatterns(patterns, ren);
  this->CurrentInput = this->RenderData;
  this->Superclass::RenderPieceStart(ren, actor);
}

void vtkRAPMapper::RenderPieceDraw(vtkRenderer* ren, vtkActor* actor)
{
  if (!this->SkipDraw)
  {
    this->Superclass::RenderPieceDraw(ren, actor);
  }
}

void vtkRAPMapper::ProcessSelectorPixelBuffers(vtkHardwareSelector* sel,
  std::vector<unsigned int>& pixeloffsets,
  vtkProp* prop)
{
  if (this->CurrentInput != this->RenderData.GetPointer())
  {
    return;
  }
  // The render data's id arrays map its triangles and vertices to the
  // input's cells and points (composed with the user's id arrays): the
  // superclass reads the arrays named here (swapped in without Modified,
  // which would rebuild the buffers).
  std::string cellIds = kInputCellIds, pointIds = kInputPointIds;
  char* userCellIds = this->CellIdArrayName;
  char* userPointIds = this->PointIdArrayName;
  this->CellIdArrayName = &cellIds[0];
  this->PointIdArrayName = &pointIds[0];
  this->Superclass::ProcessSelectorPixelBuffers(sel, pixeloffsets, prop);
  this->CellIdArrayName = userCellIds;
  this->PointIdArrayName = userPointIds;
}

bool vtkRAPMapper::GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO,
  vtkRenderer* ren,
  vtkActor* actor)
{
  // The shading mode is compiled into the shader.
  auto it = this->ShaderShading.find(&cellBO);
  return this->Superclass::GetNeedToRebuildShaders(cellBO, ren, actor) ||
         it == this->ShaderShading.end() || it->second != this->ShadingMode;
}

void vtkRAPMapper::RenderPieceFinish(vtkRenderer* ren, vtkActor* actor)
{
  if (this->SkipDraw)
  {
    return;
  }
  if (this->PatternTexture)
  {
    this->PatternTexture->Deactivate();
  }
  this->Superclass::RenderPieceFinish(ren, actor);
}

void vtkRAPMapper::UploadPatterns(vtkImageData* image, vtkRenderer* ren)
{
  if (!image)
  {
    this->PatternTexture = nullptr;
    this->PatternImage = nullptr;
    return;
  }
  if (this->PatternTexture && this->PatternImage == image &&
      image->GetMTime() == this->PatternImageTime)
  {
    return;
  }
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!renWin)
  {
    return;
  }
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* texels = image->GetPointData()->GetScalars();
  // A 2D atlas of the slices, each padded by one texel copied from the
  // opposite edge, so that bilinear filtering wraps periodically inside a
  // tile: 4 texel reads per fragment instead of a 3D texture's 8.
  const int w = dims[0], h = dims[1], slices = dims[2];
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(slices))));
  const int rows = (slices + columns - 1) / columns;
  const int atlasW = columns * (w + 2), atlasH = rows * (h + 2);
  std::vector<unsigned char> atlas(static_cast<size_t>(atlasW) * atlasH * 4, 255);
  const int comps = texels->GetNumberOfComponents();
  const unsigned char* src = static_cast<unsigned char*>(texels->GetVoidPointer(0));
  for (int k = 0; k < slices; ++k)
  {
    const int x0 = (k % columns) * (w + 2), y0 = (k / columns) * (h + 2);
    for (int y = -1; y <= h; ++y)
    {
      const int sy = (y + h) % h;
      for (int x = -1; x <= w; ++x)
      {
        const int sx = (x + w) % w;
        const unsigned char* in = src + ((static_cast<size_t>(k) * h + sy) * w + sx) * comps;
        unsigned char* out = &atlas[((static_cast<size_t>(y0 + y + 1)) * atlasW + x0 + x + 1) * 4];
        for (int c = 0; c < comps; ++c)
        {
          out[c] = in[c];
        }
      }
    }
  }
  if (this->PatternTexture)
  {
    this->PatternTexture->ReleaseGraphicsResources(renWin);
  }
  this->PatternTexture = vtkSmartPointer<vtkTextureObject>::New();
  this->PatternTexture->SetContext(renWin);
  this->PatternTexture->SetWrapS(vtkTextureObject::ClampToEdge);
  this->PatternTexture->SetWrapT(vtkTextureObject::ClampToEdge);
  this->PatternTexture->SetMinificationFilter(vtkTextureObject::Linear);
  this->PatternTexture->SetMagnificationFilter(vtkTextureObject::Linear);
  if (!this->PatternTexture->Create2DFromRaw(atlasW, atlasH, 4, VTK_UNSIGNED_CHAR, atlas.data()))
  {
    vtkErrorMacro("vtkRAPMapper: could not create the pattern texture (" << atlasW << " x "
                                                                         << atlasH << " texels)");
    this->PatternTexture = nullptr;
    return;
  }
  this->TileSize[0] = w;
  this->TileSize[1] = h;
  this->AtlasColumns = columns;
  this->AtlasSize[0] = atlasW;
  this->AtlasSize[1] = atlasH;
  this->PatternImage = image;
  this->PatternImageTime = image->GetMTime();
}

void vtkRAPMapper::ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders,
  vtkRenderer* ren,
  vtkActor* actor)
{
  std::string vs = shaders[vtkShader::Vertex]->GetSource();
  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  vtkShaderProgram::Substitute(vs,
    "//VTK::TCoord::Dec",
    "//VTK::TCoord::Dec\nin vec3 rapCoordMC;\nout vec3 rapCoordVSOutput;\n");
  vtkShaderProgram::Substitute(
    vs, "//VTK::TCoord::Impl", "//VTK::TCoord::Impl\n  rapCoordVSOutput = rapCoordMC;\n");

  // Normals exist in the fragment shader only when the actor is lit.
  const bool lit =
    this->LastBoundBO && this->PrimitiveInfo[this->LastBoundBO].LastLightComplexity > 0;
  std::string impl = R"(//VTK::TCoord::Impl
  {
    vec3 rapColour = rapNeutral;
    float rapPhase = -1.0;
    if (rapHavePatterns != 0 && rapCoordVSOutput.z > -0.5)
    {
      float rapSlice = floor(rapCoordVSOutput.z + 0.5);
      vec2 rapTile = vec2(mod(rapSlice, rapAtlasColumns), floor(rapSlice / rapAtlasColumns));
      vec2 rapST = fract(rapCoordVSOutput.xy * rapScale);
      vec2 rapTexelXY = rapTile * (rapTileSize + 2.0) + 1.0 + rapST * rapTileSize;
      vec4 rapTexel = texture(rapPatterns, rapTexelXY / rapAtlasSize);
      rapColour = rapTexel.rgb;
      rapPhase = rapTexel.a;
    }
    float rapLight = 1.0;
)";
  if (lit)
  {
    impl +=
      "    rapLight = clamp(dot(normalize(normalVCVSOutput), vec3(0.0, 0.0, 1.0)), 0.0, 1.0);\n";
  }
  if (this->ShadingMode == PHONG)
  {
    impl += "    rapColour *= rapFloor + (1.0 - rapFloor) * rapLight;\n";
  }
  else if (this->ShadingMode == GOOCH)
  {
    // Light band: chroma towards warm where lit, towards cool where not.
    impl += "    if (rapPhase > 0.6 && rapPhase < 0.9)\n"
            "    {\n"
            "      rapColour = rapGooch(rapColour, rapGoochAngle * (1.0 - 2.0 * rapLight));\n"
            "    }\n";
  }
  impl += "    gl_FragData[0] = vec4(rapColour, gl_FragData[0].a);\n  }\n";
  this->ShaderShading[this->LastBoundBO] = this->ShadingMode;
  vtkShaderProgram::Substitute(fs,
    "//VTK::TCoord::Dec",
    std::string("//VTK::TCoord::Dec\n") + kFragmentDeclarations +
      (this->ShadingMode == GOOCH ? kGoochFunctions : ""));
  vtkShaderProgram::Substitute(fs, "//VTK::TCoord::Impl", impl);
  shaders[vtkShader::Vertex]->SetSource(vs);
  shaders[vtkShader::Fragment]->SetSource(fs);
  this->Superclass::ReplaceShaderValues(shaders, ren, actor);
}

void vtkRAPMapper::SetMapperShaderParameters(vtkOpenGLHelper& cellBO,
  vtkRenderer* ren,
  vtkActor* actor)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, actor);
  vtkShaderProgram* program = cellBO.Program;
  if (!program)
  {
    return;
  }
  const bool have = this->PatternTexture && this->PatternSlices > 0;
  if (have)
  {
    this->PatternTexture->Activate();
    program->SetUniformi("rapPatterns", this->PatternTexture->GetTextureUnit());
  }
  program->SetUniformi("rapHavePatterns", have ? 1 : 0);
  program->SetUniformf(
    "rapScale", static_cast<float>(this->PatternScale * std::ldexp(1.0, this->CurrentLevel)));
  const float tile[2] = { static_cast<float>(this->TileSize[0]),
    static_cast<float>(this->TileSize[1]) };
  const float atlas[2] = { static_cast<float>(this->AtlasSize[0]),
    static_cast<float>(this->AtlasSize[1]) };
  program->SetUniform2f("rapTileSize", tile);
  program->SetUniformf("rapAtlasColumns", static_cast<float>(this->AtlasColumns));
  program->SetUniform2f("rapAtlasSize", atlas);
  program->SetUniformf("rapFloor", static_cast<float>(this->ShadingFloor));
  program->SetUniformf(
    "rapGoochAngle", static_cast<float>(this->GoochAngle * vtkMath::Pi() / 180.0));
  const float neutral[3] = { static_cast<float>(this->NeutralColor[0]),
    static_cast<float>(this->NeutralColor[1]),
    static_cast<float>(this->NeutralColor[2]) };
  program->SetUniform3f("rapNeutral", neutral);
}

void vtkRAPMapper::ReleaseGraphicsResources(vtkWindow* win)
{
  if (this->PatternTexture)
  {
    this->PatternTexture->ReleaseGraphicsResources(win);
  }
  this->PatternTexture = nullptr;
  this->PatternImage = nullptr;
  this->ShaderShading.clear();
  this->Superclass::ReleaseGraphicsResources(win);
}

void vtkRAPMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto name = [](const char* s) { return s ? s : "(none)"; };
  const char* labels[NUMBER_OF_INPUT_ARRAYS] = { "CornerCoordinatesArrayName",
    "SliceArrayName",
    "DirectionArrayName",
    "SignArrayName",
    "SingularArrayName" };
  for (int i = 0; i < NUMBER_OF_INPUT_ARRAYS; ++i)
  {
    os << indent << labels[i] << ": " << name(this->GetInputArrayName(i)) << " (association "
       << this->GetInputArrayAssociation(i) << ")\n";
  }
  os << indent << "PatternScale: " << this->PatternScale << "\n";
  os << indent << "ScreenSizeRange: (" << this->ScreenSizeRange[0] << ", "
     << this->ScreenSizeRange[1] << ")\n";
  os << indent << "CurrentLevel: " << this->CurrentLevel << "\n";
  os << indent << "ShadingMode: "
     << (this->ShadingMode == NONE ? "NONE" : (this->ShadingMode == PHONG ? "PHONG" : "GOOCH"))
     << "\n";
  os << indent << "ShadingFloor: " << this->ShadingFloor << "\n";
  os << indent << "GoochAngle: " << this->GoochAngle << "\n";
  os << indent << "NeutralColor: (" << this->NeutralColor[0] << ", " << this->NeutralColor[1]
     << ", " << this->NeutralColor[2] << ")\n";
  os << indent << "TileObjectSize: " << this->TileObjectSize << "\n";
}
