#include "vtkRAPMapper.h"

#include "vtkRAPArrays.h"
#include "vtkMath.h"
#include "vtkRAPPatternSource.h"

#include "rapPolyData.h"
#include "rapTileFrame.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkUnsignedCharArray.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <vector>

vtkStandardNewMacro(vtkRAPMapper);

namespace
{
// Corner key for sharing vertices whose render attributes agree.
struct CornerKey
{
  vtkIdType Point;
  float S, T, Slice;
  bool operator==(const CornerKey& o) const
  {
    return Point == o.Point && std::memcmp(&S, &o.S, sizeof(float)) == 0 &&
      std::memcmp(&T, &o.T, sizeof(float)) == 0 && Slice == o.Slice;
  }
};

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


/**
 * The OpenGL2 mapper that draws vtkRAPMapper's render data: VTK's polydata
 * mapper plus the RAP shader code and the 3D pattern texture.
 */
class vtkRAPOpenGLDelegate : public vtkOpenGLPolyDataMapper
{
public:
  static vtkRAPOpenGLDelegate* New();
  vtkTypeMacro(vtkRAPOpenGLDelegate, vtkOpenGLPolyDataMapper);

  // Uniform values, set by vtkRAPMapper before each render.
  float Scale = 1.0f;
  int Shading = 1;
  float Floor = 0.55f;
  float GoochTurn = 0.0f;
  float Neutral[3] = { 0.5f, 0.5f, 0.5f };

  /** Upload the pattern volume if it changed; nullptr clears it. */
  void SetPatterns(vtkImageData* image, vtkRenderer* ren);

  void ReleaseGraphicsResources(vtkWindow* win) override
  {
    if (this->PatternTexture)
    {
      this->PatternTexture->ReleaseGraphicsResources(win);
    }
    this->PatternTexture = nullptr;
    this->PatternImage = nullptr;
    this->Superclass::ReleaseGraphicsResources(win);
  }

protected:
  vtkRAPOpenGLDelegate()
  {
    this->MapDataArrayToVertexAttribute(
      "rapCoordMC", "RAPCoordinate", vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
  }

  void ReplaceShaderValues(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* actor) override;
  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor) override;
  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor) override
  {
    // The shading mode is compiled into the shader.
    auto it = this->ShaderShading.find(&cellBO);
    return this->Superclass::GetNeedToRebuildShaders(cellBO, ren, actor) ||
      it == this->ShaderShading.end() || it->second != this->Shading;
  }
  void RenderPieceFinish(vtkRenderer* ren, vtkActor* actor) override
  {
    if (this->PatternTexture)
    {
      this->PatternTexture->Deactivate();
    }
    this->Superclass::RenderPieceFinish(ren, actor);
  }

  vtkSmartPointer<vtkTextureObject> PatternTexture;
  vtkImageData* PatternImage = nullptr;
  vtkMTimeType PatternImageTime = 0;
  int Slices = 0;
  std::map<const vtkOpenGLHelper*, int> ShaderShading;
  int TileSize[2] = { 1, 1 };
  int AtlasColumns = 1;
  int AtlasSize[2] = { 1, 1 };
};
vtkStandardNewMacro(vtkRAPOpenGLDelegate);

void vtkRAPOpenGLDelegate::SetPatterns(vtkImageData* image, vtkRenderer* ren)
{
  if (!image)
  {
    this->PatternTexture = nullptr;
    this->PatternImage = nullptr;
    this->Slices = 0;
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
    vtkErrorMacro("vtkRAPMapper: could not create the pattern texture ("
      << atlasW << " x " << atlasH << " texels)");
    this->PatternTexture = nullptr;
    this->Slices = 0;
    return;
  }
  this->TileSize[0] = w;
  this->TileSize[1] = h;
  this->AtlasColumns = columns;
  this->AtlasSize[0] = atlasW;
  this->AtlasSize[1] = atlasH;
  this->PatternImage = image;
  this->PatternImageTime = image->GetMTime();
  this->Slices = dims[2];
}

vtkRAPMapper::vtkRAPMapper()
  : CornerCoordinatesArrayName(nullptr)
  , SliceArrayName(nullptr)
  , DirectionArrayName(nullptr)
  , SignArrayName(nullptr)
  , SingularArrayName(nullptr)
  , PatternScale(1.0)
  , CurrentLevel(0)
  , ShadingMode(PHONG)
  , ShadingFloor(0.55)
  , GoochAngle(35.0)
  , TileObjectSize(0.0)
  , LastBadPatterns(nullptr)
  , PatternSlices(0)
  , Delegate(vtkSmartPointer<vtkRAPOpenGLDelegate>::New())
{
  this->SetNumberOfInputPorts(2);
  this->SetCornerCoordinatesArrayName(vtkRAPArrays::GetName(vtkRAPArrays::RAP_CORNER_COORDINATES));
  this->SetSliceArrayName(vtkRAPArrays::GetName(vtkRAPArrays::RAP_SLICE));
  this->SetDirectionArrayName(vtkRAPArrays::GetName(vtkRAPArrays::RAP_DIRECTION));
  this->SetSignArrayName(vtkRAPArrays::GetName(vtkRAPArrays::RAP_SIGN));
  this->SetSingularArrayName(vtkRAPArrays::GetName(vtkRAPArrays::RAP_SINGULAR));
  this->ScreenSizeRange[0] = this->ScreenSizeRange[1] = 0.0;
  this->NeutralColor[0] = this->NeutralColor[1] = this->NeutralColor[2] = 0.5;
  this->ScalarVisibilityOff();
  this->Delegate->ScalarVisibilityOff();
  this->Delegate->StaticOn();
}

vtkRAPMapper::~vtkRAPMapper()
{
  this->SetCornerCoordinatesArrayName(nullptr);
  this->SetSliceArrayName(nullptr);
  this->SetDirectionArrayName(nullptr);
  this->SetSignArrayName(nullptr);
  this->SetSingularArrayName(nullptr);
}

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

namespace
{
// The input arrays the render data comes from (see the class description).
struct RenderArrays
{
  vtkDataArray* Corners = nullptr;
  vtkDataArray* TCoords = nullptr;
  vtkDataArray* Slice = nullptr;
  vtkDataArray* Direction = nullptr;
  bool DirectionOnPoints = false;
  vtkDataArray* Sign = nullptr;
  bool SignOnPoints = false;
  vtkDataArray* Singular = nullptr;
  vtkDataArray* Normals = nullptr;
  vtkSmartPointer<vtkPolyData> ComputedNormals; // owns Normals when they are computed
};

// Builds the render data one polygon (or strip triangle) at a time: corners
// whose point, coordinates and slice agree share one vertex.
class RenderBuilder
{
public:
  RenderBuilder(vtkPolyData* input, const RenderArrays& arrays, int slices, vtkIdType corners)
    : Input(input)
    , Arrays(arrays)
    , Slices(slices)
  {
    this->Points->SetDataTypeToDouble();
    this->Normals->SetName("Normals");
    this->Normals->SetNumberOfComponents(3);
    this->Coords->SetName("RAPCoordinate");
    this->Coords->SetNumberOfComponents(3);
    this->Points->Allocate(corners);
    this->Normals->Allocate(3 * corners);
    this->Coords->Allocate(3 * corners);
    this->Triangles->AllocateEstimate(corners / 3 + 1, 3);
    this->FirstShared.assign(static_cast<size_t>(input->GetNumberOfPoints()), -1);
    this->Keys.reserve(static_cast<size_t>(corners));
    this->NextShared.reserve(static_cast<size_t>(corners));
  }

  /**
   * One polygon of cell cellId: n points pts, whose per-corner coordinates
   * are corner[k] of the cell's cellSize corners; quad: a polygon cell of 4
   * points (the quad's own corners are its fallback coordinates).
   */
  void Add(vtkIdType cellId, vtkIdType n, const vtkIdType* pts, const int* corner,
    vtkIdType cellSize, bool quad);

  void Finish(vtkPolyData* output)
  {
    output->SetPoints(this->Points);
    output->SetPolys(this->Triangles);
    output->GetPointData()->SetNormals(this->Normals);
    output->GetPointData()->AddArray(this->Coords);
  }

  vtkIdType WithoutCoordinates = 0;
  double SizeSum = 0.0, SizeWeight = 0.0;

private:
  bool Coordinates(vtkIdType cellId, vtkIdType n, const vtkIdType* pts, const int* corner,
    vtkIdType cellSize, bool quad);
  bool SliceOf(vtkIdType cellId, vtkIdType n, const vtkIdType* pts, const rap::TileFrame& jac,
    double& slice) const;

  vtkPolyData* Input;
  const RenderArrays& Arrays;
  const int Slices;
  vtkNew<vtkPoints> Points;
  vtkNew<vtkFloatArray> Normals;
  vtkNew<vtkFloatArray> Coords;
  vtkNew<vtkCellArray> Triangles;
  // The shared vertices, chained per input point (most points have one or
  // a few): the first vertex of each point, each vertex's key and the next
  // vertex of its point, -1 ending a chain. Vertex ids are in first-seen
  // order, as a map from key to id would give them.
  std::vector<vtkIdType> FirstShared;
  std::vector<CornerKey> Keys;
  std::vector<vtkIdType> NextShared;
  std::vector<Eigen::Vector2d> Q;
  std::vector<Eigen::Vector3d> P;
  std::vector<vtkIdType> Ids;
};

// The corners' RAP coordinates into Q: per-corner array, texture
// coordinates, or the quad's own corners; false when there are none.
bool RenderBuilder::Coordinates(vtkIdType cellId, vtkIdType n, const vtkIdType* pts,
  const int* corner, vtkIdType cellSize, bool quad)
{
  vtkDataArray* corners = this->Arrays.Corners;
  this->Q.assign(n, Eigen::Vector2d::Zero());
  if (corners && corners->GetNumberOfComponents() >= 2 * cellSize)
  {
    for (vtkIdType k = 0; k < n; ++k)
    {
      this->Q[k] = { corners->GetComponent(cellId, 2 * corner[k]),
        corners->GetComponent(cellId, 2 * corner[k] + 1) };
    }
  }
  else if (this->Arrays.TCoords)
  {
    for (vtkIdType k = 0; k < n; ++k)
    {
      this->Q[k] = { this->Arrays.TCoords->GetComponent(pts[k], 0),
        this->Arrays.TCoords->GetComponent(pts[k], 1) };
    }
  }
  else if (quad)
  {
    this->Q = { { 0.0, 0.0 }, { 1.0, 0.0 }, { 1.0, 1.0 }, { 0.0, 1.0 } };
  }
  else
  {
    ++this->WithoutCoordinates;
    return false;
  }
  bool finite = true;
  for (const Eigen::Vector2d& c : this->Q)
  {
    finite = finite && c.allFinite();
  }
  return finite;
}

// The direction slice: the slice array, or the direction's slice in the
// cell's (s, t) frame (jac maps coordinate directions to space; the rule of
// vtkRAPOrient, rapTileFrame), then the sign rule (vtkRAPArrays::SignedSlice).
bool RenderBuilder::SliceOf(vtkIdType cellId, vtkIdType n, const vtkIdType* pts,
  const rap::TileFrame& jac, double& slice) const
{
  const RenderArrays& a = this->Arrays;
  int s = 0;
  if (a.Slice)
  {
    const double value = std::round(a.Slice->GetComponent(cellId, 0));
    if (!(value >= 0.0))
    {
      return false;
    }
    s = static_cast<int>(std::fmod(value, static_cast<double>(this->Slices)));
  }
  else if (a.Direction)
  {
    Eigen::Vector3d w = Eigen::Vector3d::Zero(), first = Eigen::Vector3d::Zero();
    for (vtkIdType k = 0; k < (a.DirectionOnPoints ? n : 1); ++k)
    {
      Eigen::Vector3d d;
      a.Direction->GetTuple(a.DirectionOnPoints ? pts[k] : cellId, d.data());
      w += d;
      first = k == 0 ? d : first;
    }
    if (a.DirectionOnPoints && w.norm() < 1e-6 * first.norm())
    {
      w = first;
    }
    s = rap::SliceOfDirection(jac, w, this->Slices);
    if (s < 0)
    {
      return false;
    }
  }
  double signSum = 0.0;
  for (vtkIdType k = 0; a.Sign && k < (a.SignOnPoints ? n : 1); ++k)
  {
    signSum += a.Sign->GetComponent(a.SignOnPoints ? pts[k] : cellId, 0);
  }
  slice = vtkRAPArrays::SignedSlice(s, signSum, this->Slices);
  return true;
}

void RenderBuilder::Add(vtkIdType cellId, vtkIdType n, const vtkIdType* pts, const int* corner,
  vtkIdType cellSize, bool quad)
{
  this->P.resize(n);
  for (vtkIdType k = 0; k < n; ++k)
  {
    this->Input->GetPoint(pts[k], this->P[k].data());
  }
  bool pattern = this->Coordinates(cellId, n, pts, corner, cellSize, quad);
  if (pattern && this->Arrays.Singular && this->Arrays.Singular->GetComponent(cellId, 0) != 0.0)
  {
    pattern = false;
  }
  // Affine fit P ~ Pc + J (Q - Qc): J maps coordinate directions to space.
  rap::TileFrame jac = rap::TileFrame::Zero();
  pattern = pattern && rap::FitTileFrame(this->P.data(), this->Q.data(), this->P.size(), jac);
  double slice = 0.0;
  pattern = pattern && this->SliceOf(cellId, n, pts, jac, slice);
  if (pattern)
  {
    // World area of one unit of coordinate area: a tile's area.
    const double tileArea = jac.col(0).cross(jac.col(1)).norm();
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
  const float sliceValue = pattern ? static_cast<float>(slice) : -1.0f;
  this->Ids.resize(n);
  for (vtkIdType k = 0; k < n; ++k)
  {
    const CornerKey key{ pts[k], static_cast<float>(pattern ? this->Q[k].x() : 0.0),
      static_cast<float>(pattern ? this->Q[k].y() : 0.0), sliceValue };
    vtkIdType id = this->FirstShared[pts[k]];
    while (id >= 0 && !(this->Keys[id] == key))
    {
      id = this->NextShared[id];
    }
    if (id < 0)
    {
      id = this->Points->InsertNextPoint(this->P[k].data());
      double normal[3];
      this->Arrays.Normals->GetTuple(pts[k], normal);
      this->Normals->InsertNextTuple(normal);
      const float c[3] = { key.S, key.T, sliceValue };
      this->Coords->InsertNextTypedTuple(c);
      this->Keys.push_back(key);
      this->NextShared.push_back(this->FirstShared[pts[k]]);
      this->FirstShared[pts[k]] = id;
    }
    this->Ids[k] = id;
  }
  for (vtkIdType k = 1; k + 1 < n; ++k)
  {
    const vtkIdType tri[3] = { this->Ids[0], this->Ids[k], this->Ids[k + 1] };
    this->Triangles->InsertNextCell(3, tri);
  }
}
}

namespace
{
// The cell (or point) array name of the right shape, else nullptr: an
// array of the wrong shape is reported on self and left out, and the render
// goes on without it.
vtkDataArray* FindArray(vtkRAPMapper* self, vtkPolyData* input, const char* name,
  bool pointsAllowed, bool cellsAllowed, int minComps, int maxComps, const char* what,
  bool& onPoints)
{
  onPoints = false;
  if (!name || !*name)
  {
    return nullptr;
  }
  vtkDataArray* a = cellsAllowed ? input->GetCellData()->GetArray(name) : nullptr;
  if (!a && pointsAllowed)
  {
    a = input->GetPointData()->GetArray(name);
    onPoints = a != nullptr;
  }
  std::string error;
  if (a && (a->GetNumberOfComponents() < minComps || a->GetNumberOfComponents() > maxComps))
  {
    vtkErrorWithObjectMacro(self, "vtkRAPMapper: "
        << what << " array '" << name << "' has " << a->GetNumberOfComponents()
        << " components; expected "
        << (minComps == maxComps ? std::to_string(minComps)
                                 : std::to_string(minComps) + " to " + std::to_string(maxComps))
        << ". Ignoring it.");
    return nullptr;
  }
  const int association = onPoints ? vtkDataObject::POINT : vtkDataObject::CELL;
  if (a && !rap::CheckArrayLength(a, input, association, error))
  {
    vtkErrorWithObjectMacro(self, "vtkRAPMapper: " << what << " " << error << ". Ignoring it.");
    return nullptr;
  }
  return a;
}

// The input's point normals, or smooth ones computed on the input topology
// (no splitting, no reordering, so that cell corners keep their order).
void FindNormals(vtkPolyData* input, RenderArrays& arrays)
{
  arrays.Normals = input->GetPointData()->GetNormals();
  if (arrays.Normals && arrays.Normals->GetNumberOfComponents() == 3 &&
    arrays.Normals->GetNumberOfTuples() == input->GetNumberOfPoints())
  {
    return;
  }
  vtkNew<vtkPolyData> copy;
  copy->SetPoints(input->GetPoints());
  copy->SetPolys(input->GetPolys());
  copy->SetStrips(input->GetStrips());
  vtkNew<vtkPolyDataNormals> normalFilter;
  normalFilter->SetInputData(copy);
  normalFilter->SplittingOff();
  normalFilter->ConsistencyOff();
  normalFilter->ComputeCellNormalsOff();
  normalFilter->Update();
  arrays.ComputedNormals = normalFilter->GetOutput();
  arrays.Normals = arrays.ComputedNormals->GetPointData()->GetNormals();
}

// The arrays BuildRenderData uses (see FindArray).
RenderArrays FindRenderArrays(vtkRAPMapper* self, vtkPolyData* input)
{
  RenderArrays arrays;
  bool onPoints = false;
  arrays.Corners = FindArray(self, input, self->GetCornerCoordinatesArrayName(), false, true, 6,
    VTK_INT_MAX, "corner coordinate", onPoints);
  if (arrays.Corners && arrays.Corners->GetNumberOfComponents() % 2 != 0)
  {
    vtkErrorWithObjectMacro(self, "vtkRAPMapper: corner coordinate array '"
        << self->GetCornerCoordinatesArrayName() << "' has "
        << arrays.Corners->GetNumberOfComponents()
        << " components; it needs (s, t) pairs. Ignoring it.");
    arrays.Corners = nullptr;
  }
  std::string error;
  arrays.TCoords = input->GetPointData()->GetTCoords();
  if (arrays.TCoords && arrays.TCoords->GetNumberOfComponents() < 2)
  {
    vtkErrorWithObjectMacro(self, "vtkRAPMapper: the texture coordinates have "
        << arrays.TCoords->GetNumberOfComponents()
        << " component; RAP coordinates need 2. Ignoring them.");
    arrays.TCoords = nullptr;
  }
  if (arrays.TCoords && !rap::CheckArrayLength(arrays.TCoords, input, vtkDataObject::POINT, error))
  {
    vtkErrorWithObjectMacro(
      self, "vtkRAPMapper: texture coordinates: " << error << ". Ignoring them.");
    arrays.TCoords = nullptr;
  }
  arrays.Slice =
    FindArray(self, input, self->GetSliceArrayName(), false, true, 1, 1, "slice", onPoints);
  arrays.Direction = FindArray(self, input, self->GetDirectionArrayName(), true, true, 3, 3,
    "direction", arrays.DirectionOnPoints);
  arrays.Sign = FindArray(
    self, input, self->GetSignArrayName(), true, true, 1, 1, "sign", arrays.SignOnPoints);
  arrays.Singular = FindArray(
    self, input, self->GetSingularArrayName(), false, true, 1, 1, "singular flag", onPoints);
  FindNormals(input, arrays);
  return arrays;
}
}

void vtkRAPMapper::BuildRenderData(vtkPolyData* input)
{
  this->RenderData->Initialize();
  this->RenderDataTime.Modified();
  this->TileObjectSize = 0.0;

  vtkCellArray* polys = input->GetPolys();
  vtkCellArray* strips = input->GetStrips();
  const vtkIdType numPolys = polys ? polys->GetNumberOfCells() : 0;
  const vtkIdType numStrips = strips ? strips->GetNumberOfCells() : 0;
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
  const RenderArrays arrays = FindRenderArrays(this, input);
  if (!arrays.Normals)
  {
    vtkErrorMacro("vtkRAPMapper: no normals could be computed; nothing is drawn");
    return;
  }
  const vtkIdType corners = (numPolys ? polys->GetNumberOfConnectivityIds() : 0) +
    (numStrips ? 3 * strips->GetNumberOfConnectivityIds() : 0);
  RenderBuilder builder(input, arrays, std::max(this->PatternSlices, 1), corners);
  const vtkIdType polyOffset = input->GetNumberOfVerts() + input->GetNumberOfLines();
  std::vector<int> identity;
  vtkIdType index = 0;
  auto iter = vtk::TakeSmartPointer(polys->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++index)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    iter->GetCurrentCell(npts, pts);
    for (vtkIdType k = static_cast<vtkIdType>(identity.size()); k < npts; ++k)
    {
      identity.push_back(static_cast<int>(k));
    }
    if (npts >= 3)
    {
      builder.Add(polyOffset + index, npts, pts, identity.data(), npts, npts == 4);
    }
  }
  // Strips: each triangle on its own, every other one turned to keep the
  // strip's orientation; its corners index the strip's corner list.
  iter = vtk::TakeSmartPointer(strips->NewIterator());
  index = 0;
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++index)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    iter->GetCurrentCell(npts, pts);
    for (vtkIdType k = 0; k + 2 < npts; ++k)
    {
      const bool odd = k % 2 != 0;
      const int corner[3] = { static_cast<int>(odd ? k + 1 : k), static_cast<int>(odd ? k : k + 1),
        static_cast<int>(k + 2) };
      const vtkIdType tri[3] = { pts[corner[0]], pts[corner[1]], pts[corner[2]] };
      builder.Add(polyOffset + numPolys + index, 3, tri, corner, npts, false);
    }
  }
  if (builder.WithoutCoordinates > 0)
  {
    vtkErrorMacro("vtkRAPMapper: "
      << builder.WithoutCoordinates << " of " << numPolys + numStrips
      << " polygons have no RAP coordinates (no cell array '"
      << (this->CornerCoordinatesArrayName ? this->CornerCoordinatesArrayName : "")
      << "', no texture coordinates, and they are not quads); they get the neutral colour. "
         "vtkRAPOrient computes coordinates for triangle meshes.");
  }
  this->TileObjectSize = builder.SizeWeight > 0.0 ? builder.SizeSum / builder.SizeWeight : 0.0;
  builder.Finish(this->RenderData);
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
    const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
      0.5 * (bounds[4] + bounds[5]) };
    const double depth = (centre[0] - pos[0]) * dop[0] + (centre[1] - pos[1]) * dop[1] +
      (centre[2] - pos[2]) * dop[2];
    if (!(depth > 0.0))
    {
      return 0.0;
    }
    pixelsPerUnit =
      size[1] / (2.0 * depth * std::tan(0.5 * cam->GetViewAngle() * vtkMath::Pi() / 180.0));
  }
  return this->TileObjectSize * scale / this->PatternScale * pixelsPerUnit;
}

void vtkRAPMapper::RenderPiece(vtkRenderer* ren, vtkActor* actor)
{
  vtkPolyData* input = this->GetInput();
  if (!input)
  {
    vtkErrorMacro("vtkRAPMapper: no input");
    return;
  }
  this->InvokeEvent(vtkCommand::StartEvent, nullptr);
  if (!this->Static)
  {
    this->GetInputAlgorithm()->Update();
  }
  this->InvokeEvent(vtkCommand::EndEvent, nullptr);
  input = this->GetInput();
  if (!input)
  {
    return;
  }
  vtkImageData* patterns = this->UpdatePatterns();
  // Rebuild only when the input or what the render data depends on changed
  // (not for shading or screen-size settings, which are uniforms).
  auto name = [](const char* s) { return std::string(s ? s : "") + '\n'; };
  const std::string key = name(this->CornerCoordinatesArrayName) + name(this->SliceArrayName) +
    name(this->DirectionArrayName) + name(this->SignArrayName) + name(this->SingularArrayName) +
    std::to_string(this->PatternSlices);
  if (this->RenderDataTime < input->GetMTime() || key != this->RenderDataKey)
  {
    this->BuildRenderData(input);
    this->RenderDataKey = key;
  }
  if (this->RenderData->GetNumberOfPolys() == 0)
  {
    return;
  }

  this->CurrentLevel = 0;
  if (this->ScreenSizeRange[0] > 0.0)
  {
    const double lo = this->ScreenSizeRange[0];
    const double hi = std::max(this->ScreenSizeRange[1], 2.0 * lo);
    double pixels = this->EstimateTileScreenSize(ren, actor);
    // Only finer levels nest inside the coordinates' own tiles.
    while (pixels > hi && this->CurrentLevel < 20)
    {
      pixels *= 0.5;
      ++this->CurrentLevel;
    }
  }

  vtkRAPOpenGLDelegate* gl = this->Delegate;
  if (gl->GetInput() != this->RenderData)
  {
    gl->SetInputData(this->RenderData);
  }
  gl->SetPatterns(patterns, ren);
  gl->Scale = static_cast<float>(this->PatternScale * std::ldexp(1.0, this->CurrentLevel));
  gl->Shading = this->ShadingMode;
  gl->Floor = static_cast<float>(this->ShadingFloor);
  gl->GoochTurn = static_cast<float>(this->GoochAngle * vtkMath::Pi() / 180.0);
  for (int i = 0; i < 3; ++i)
  {
    gl->Neutral[i] = static_cast<float>(this->NeutralColor[i]);
  }
  // Forward what the outer mapper's users may set on it.
  gl->SetResolveCoincidentTopology(this->GetResolveCoincidentTopology());
  gl->SetClippingPlanes(this->GetClippingPlanes());
  gl->RenderPiece(ren, actor);
}

void vtkRAPOpenGLDelegate::ReplaceShaderValues(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* actor)
{
  std::string vs = shaders[vtkShader::Vertex]->GetSource();
  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  vtkShaderProgram::Substitute(vs, "//VTK::TCoord::Dec",
    "//VTK::TCoord::Dec\nin vec3 rapCoordMC;\nout vec3 rapCoordVSOutput;\n");
  vtkShaderProgram::Substitute(
    vs, "//VTK::TCoord::Impl", "//VTK::TCoord::Impl\n  rapCoordVSOutput = rapCoordMC;\n");

  // Normals exist in the fragment shader only when the actor is lit.
  const bool lit = this->LastBoundBO &&
    this->PrimitiveInfo[this->LastBoundBO].LastLightComplexity > 0;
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
    impl += "    rapLight = clamp(dot(normalize(normalVCVSOutput), vec3(0.0, 0.0, 1.0)), 0.0, 1.0);\n";
  }
  if (this->Shading == vtkRAPMapper::PHONG)
  {
    impl += "    rapColour *= rapFloor + (1.0 - rapFloor) * rapLight;\n";
  }
  else if (this->Shading == vtkRAPMapper::GOOCH)
  {
    // Light band: chroma towards warm where lit, towards cool where not.
    impl += "    if (rapPhase > 0.6 && rapPhase < 0.9)\n"
            "    {\n"
            "      rapColour = rapGooch(rapColour, rapGoochAngle * (1.0 - 2.0 * rapLight));\n"
            "    }\n";
  }
  impl += "    gl_FragData[0] = vec4(rapColour, gl_FragData[0].a);\n  }\n";
  this->ShaderShading[this->LastBoundBO] = this->Shading;
  vtkShaderProgram::Substitute(fs, "//VTK::TCoord::Dec",
    std::string("//VTK::TCoord::Dec\n") + kFragmentDeclarations +
      (this->Shading == vtkRAPMapper::GOOCH ? kGoochFunctions : ""));
  vtkShaderProgram::Substitute(fs, "//VTK::TCoord::Impl", impl);
  shaders[vtkShader::Vertex]->SetSource(vs);
  shaders[vtkShader::Fragment]->SetSource(fs);
  this->Superclass::ReplaceShaderValues(shaders, ren, actor);
}

void vtkRAPOpenGLDelegate::SetMapperShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, actor);
  vtkShaderProgram* program = cellBO.Program;
  if (!program)
  {
    return;
  }
  const bool have = this->PatternTexture && this->Slices > 0;
  if (have)
  {
    this->PatternTexture->Activate();
    program->SetUniformi("rapPatterns", this->PatternTexture->GetTextureUnit());
  }
  program->SetUniformi("rapHavePatterns", have ? 1 : 0);
  program->SetUniformf("rapScale", this->Scale);
  const float tile[2] = { static_cast<float>(this->TileSize[0]),
    static_cast<float>(this->TileSize[1]) };
  const float atlas[2] = { static_cast<float>(this->AtlasSize[0]),
    static_cast<float>(this->AtlasSize[1]) };
  program->SetUniform2f("rapTileSize", tile);
  program->SetUniformf("rapAtlasColumns", static_cast<float>(this->AtlasColumns));
  program->SetUniform2f("rapAtlasSize", atlas);
  program->SetUniformf("rapFloor", this->Floor);
  program->SetUniformf("rapGoochAngle", this->GoochTurn);
  program->SetUniform3f("rapNeutral", this->Neutral);
}

void vtkRAPMapper::ReleaseGraphicsResources(vtkWindow* win)
{
  this->Delegate->ReleaseGraphicsResources(win);
  this->Superclass::ReleaseGraphicsResources(win);
}

void vtkRAPMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto name = [](const char* s) { return s ? s : "(none)"; };
  os << indent << "CornerCoordinatesArrayName: " << name(this->CornerCoordinatesArrayName) << "\n";
  os << indent << "SliceArrayName: " << name(this->SliceArrayName) << "\n";
  os << indent << "DirectionArrayName: " << name(this->DirectionArrayName) << "\n";
  os << indent << "SignArrayName: " << name(this->SignArrayName) << "\n";
  os << indent << "SingularArrayName: " << name(this->SingularArrayName) << "\n";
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
