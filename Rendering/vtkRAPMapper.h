/**
 * @class   vtkRAPMapper
 * @brief   Renders repeated asymmetric patterns (RAPs) on the cells of a surface.
 *
 * vtkRAPMapper is a vtkOpenGLPolyDataMapper (as VTK's vtkSurfaceLICMapper
 * is) with its own shader code and the pattern slices packed into one 2D
 * texture atlas. It draws a copy of the input whose points are split where
 * the cells' RAP coordinates or slices disagree (rap::TileVertexBuilder,
 * rebuilt only when the input or the array choice changes), and every
 * vtkMapper and vtkOpenGLPolyDataMapper setting applies to that drawing as
 * it would to the input's: clipping planes, coincident-topology resolution
 * (polygon offset), Static, the vertex-buffer shift and scale, and
 * hardware selection (vtkHardwareSelector), which reports the INPUT's cell
 * and point ids (composed with CellIdArrayName / PointIdArrayName when
 * these name vtkIdTypeArrays of the input). GetBounds is the input's.
 * Scalar colouring does not apply (the pattern is the colour). It textures every polygon with
 * one tile of the RAP volume texture (vtkRAPPatternSource, input port 1, or a
 * default one). Each cell needs RAP coordinates for its corners and a
 * direction slice; the mapper takes them, in this order of preference, from:
 *
 * The input arrays are chosen with SetInputArrayToProcess (indices in
 * InputArrays below; the Set*ArrayName methods set them by name) and read
 * through vtkRAPArrays::Find, with the contract's shapes:
 *
 * - coordinates: a cell array of per-corner (s, t) pairs
 *   (CornerCoordinatesArrayName, default "RAPCornerCoordinates", at least
 *   2 x corners components, as vtkRAPOrient writes for triangle meshes);
 *   else the point texture coordinates (a user's own UV map); else, for quads,
 *   the quad's own corners (0,0), (1,0), (1,1), (0,1) in cell order (the
 *   paper's one RAP per quad). Cells with none of these get the neutral colour.
 * - slice: a cell array (SliceArrayName, default "RAPSlice", 0 to
 *   NumberOfDirections - 1, negative for no pattern); else the angle of a
 *   direction array (DirectionArrayName, default "RAPDirection", point or cell
 *   3-vectors, points first) mapped into the cell's (s, t) frame; else slice 0,
 *   motion along +s.
 * - sign: a point or cell array (SignArrayName, default "RAPSign", points
 *   first); a negative
 *   value reverses the motion (the slice turns by 180 degrees). Per-point signs
 *   are resolved per cell by the sign of their sum.
 * - singular cells: a cell array (SingularArrayName, default "RAPSingular");
 *   non-zero cells get the neutral colour.
 *
 * Shading: NONE (the pattern colours as they are), PHONG (default; colours
 * scaled by ShadingFloor + (1 - ShadingFloor) * Lambert(headlight), a positive
 * factor per pixel, so the four bands keep their luminance order) and GOOCH
 * (CIELAB Gooch: every band keeps its L*, the light band's chroma turns
 * towards warm where lit and cool where not, by up to GoochAngle degrees).
 * Shading needs the actor's lighting on; with it off, colours are unshaded.
 *
 * Screen size: PatternScale multiplies the coordinates (tiles per coordinate
 * unit, default 1). With ScreenSizeRange (min, max pixels) set, each render
 * measures the on-screen tile size and picks a nested level, multiplying the
 * coordinates by 2^level so that a tile stays inside the range as the camera
 * zooms (max is raised to 2 min if it is smaller, so a level always fits).
 *
 * Cells: polygons (fan-triangulated) and triangle strips (each strip
 * triangle with the strip's cell arrays and the corner coordinates of its
 * three points); vertices and lines are not drawn.
 *
 * Bad input (no polygons or strips, a cell that refers to a point past the
 * last one, arrays with the wrong number of components or not one tuple per
 * point or cell) raises a vtkErrorMacro and renders the plain surface in the
 * neutral colour, without the bad array, or nothing; it never crashes.
 *
 * @sa vtkRAPPatternSource vtkRAPOrient
 */
#ifndef vtkRAPMapper_h
#define vtkRAPMapper_h

#include "vtkOpenGLPolyDataMapper.h"
#include "vtkRAPRenderingModule.h" // for export macro

#include "vtkNew.h"          // for vtkNew
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <map>    // for std::map
#include <string> // for std::string
#include <vector> // for std::vector

class vtkImageData;
class vtkPolyData;
class vtkHardwareSelector;
class vtkTextureObject;
class vtkRAPPatternSource;

class VTKRAPRENDERING_EXPORT vtkRAPMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkRAPMapper* New();
  vtkTypeMacro(vtkRAPMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The pattern volume (input port 1): a 3D image of RGBA unsigned char
   * tiles, one slice per direction, like vtkRAPPatternSource's output. When
   * nothing is connected the mapper uses its own default vtkRAPPatternSource.
   */
  void SetPatternConnection(vtkAlgorithmOutput* output);
  void SetPatternData(vtkImageData* patterns);
  /** The default pattern source, used when port 1 is empty (to change its settings). */
  vtkRAPPatternSource* GetDefaultPatternSource();
  ///@}

  /**
   * The indices of SetInputArrayToProcess(index, 0, 0, association, name)
   * (defaults: the names in the class description). The association is
   * vtkDataObject::FIELD_ASSOCIATION_CELLS for CORNER_COORDINATES_ARRAY,
   * SLICE_ARRAY and SINGULAR_ARRAY, FIELD_ASSOCIATION_POINTS_THEN_CELLS
   * (the default) or one of the two for DIRECTION_ARRAY and SIGN_ARRAY. A
   * null or empty name turns the array off.
   */
  enum InputArrays
  {
    CORNER_COORDINATES_ARRAY = 0,
    SLICE_ARRAY,
    DIRECTION_ARRAY,
    SIGN_ARRAY,
    SINGULAR_ARRAY,
    NUMBER_OF_INPUT_ARRAYS
  };

  ///@{
  /**
   * Array names: SetInputArrayToProcess on the index above, with its
   * default association (Get: the name chosen, or nullptr).
   */
  void SetCornerCoordinatesArrayName(const char* name);
  const char* GetCornerCoordinatesArrayName();
  void SetSliceArrayName(const char* name);
  const char* GetSliceArrayName();
  void SetDirectionArrayName(const char* name);
  const char* GetDirectionArrayName();
  void SetSignArrayName(const char* name);
  const char* GetSignArrayName();
  void SetSingularArrayName(const char* name);
  const char* GetSingularArrayName();
  ///@}

  ///@{
  /** Tiles per unit of RAP coordinates (default 1). */
  vtkSetClampMacro(PatternScale, double, 1e-6, 1e6);
  vtkGetMacro(PatternScale, double);
  ///@}

  ///@{
  /**
   * On-screen tile size range in pixels (default 0, 0: off). See the class
   * description.
   */
  vtkSetVector2Macro(ScreenSizeRange, double);
  vtkGetVector2Macro(ScreenSizeRange, double);
  ///@}

  /** Nested level chosen at the last render (0 without screen size control). */
  vtkGetMacro(CurrentLevel, int);

  /**
   * On-screen size in pixels of one tile at level 0 for this renderer's camera
   * and the actor's transform (measured at the centre of the bounds). Returns
   * 0 when it cannot be measured (no cells with coordinates, no camera).
   */
  double EstimateTileScreenSize(vtkRenderer* ren, vtkActor* actor);

  /** Mean object-space size of one tile at PatternScale 1 (after the last build). */
  vtkGetMacro(TileObjectSize, double);

  enum ShadingModes
  {
    NONE = 0,
    PHONG = 1,
    GOOCH = 2
  };

  ///@{
  /** Shading (default PHONG). */
  vtkSetClampMacro(ShadingMode, int, NONE, GOOCH);
  vtkGetMacro(ShadingMode, int);
  void SetShadingModeToNone() { this->SetShadingMode(NONE); }
  void SetShadingModeToPhong() { this->SetShadingMode(PHONG); }
  void SetShadingModeToGooch() { this->SetShadingMode(GOOCH); }
  ///@}

  ///@{
  /** Darkest Phong factor, reached where the surface faces away from the light (default 0.55). */
  vtkSetClampMacro(ShadingFloor, double, 0.0, 1.0);
  vtkGetMacro(ShadingFloor, double);
  ///@}

  ///@{
  /** Largest chroma rotation of the light band in GOOCH shading, degrees (default 35). */
  vtkSetClampMacro(GoochAngle, double, 0.0, 180.0);
  vtkGetMacro(GoochAngle, double);
  ///@}

  ///@{
  /** Colour of cells without a pattern (singular or without coordinates; default 0.5 grey). */
  vtkSetVector3Macro(NeutralColor, double);
  vtkGetVector3Macro(NeutralColor, double);
  ///@}

  /** Number of vertices and triangles sent to OpenGL at the last build. */
  vtkIdType GetNumberOfRenderedPoints();
  vtkIdType GetNumberOfRenderedTriangles();

  void ReleaseGraphicsResources(vtkWindow* win) override;
  /** Reports the input's cell and point ids (see the class description). */
  void ProcessSelectorPixelBuffers(vtkHardwareSelector* sel,
    std::vector<unsigned int>& pixeloffsets,
    vtkProp* prop) override;

  vtkRAPMapper(const vtkRAPMapper&) = delete;
  void operator=(const vtkRAPMapper&) = delete;

protected:
  vtkRAPMapper();
  ~vtkRAPMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  /**
   * Rebuild the render data (the split copy drawn) from the input's
   * polygons and triangle strips (after checking that every cell refers to
   * existing points; nothing is drawn otherwise).
   */
  void BuildRenderData(vtkPolyData* input);
  /** The render data for input, rebuilt if it is out of date; false: nothing to draw. */
  bool UpdateRenderData(vtkPolyData* input);
  /** The nested level for ScreenSizeRange at this render (0 without it). */
  int ChooseLevel(vtkRenderer* ren, vtkActor* actor);
  /** The pattern volume to use, or nullptr (with an error) if it is unusable. */
  vtkImageData* UpdatePatterns();
  /** Upload the pattern volume as the texture atlas if it changed; nullptr clears it. */
  void UploadPatterns(vtkImageData* image, vtkRenderer* ren);

  // The RAP shader code and uniforms (vtkOpenGLPolyDataMapper's hooks).
  void ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders,
    vtkRenderer* ren,
    vtkActor* actor) override;
  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO,
    vtkRenderer* ren,
    vtkActor* actor) override;
  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor) override;
  void RenderPieceStart(vtkRenderer* ren, vtkActor* actor) override;
  void RenderPieceDraw(vtkRenderer* ren, vtkActor* actor) override;
  void RenderPieceFinish(vtkRenderer* ren, vtkActor* actor) override;

  /** The input array index's name and field association. */
  const char* GetInputArrayName(int index);
  int GetInputArrayAssociation(int index);

  double PatternScale;
  double ScreenSizeRange[2];
  int CurrentLevel;
  int ShadingMode;
  double ShadingFloor;
  double GoochAngle;
  double NeutralColor[3];
  double TileObjectSize;

  vtkNew<vtkPolyData> RenderData;
  vtkTimeStamp RenderDataTime;
  std::string RenderDataKey;
  vtkNew<vtkRAPPatternSource> DefaultPatterns;
  vtkImageData* LastBadPatterns;
  int PatternSlices;

  // The pattern atlas on the GPU and the shading compiled into each shader.
  vtkSmartPointer<vtkTextureObject> PatternTexture;
  vtkImageData* PatternImage = nullptr;
  vtkMTimeType PatternImageTime = 0;
  int TileSize[2] = { 1, 1 };
  int AtlasColumns = 1;
  int AtlasSize[2] = { 1, 1 };
  std::map<const vtkOpenGLHelper*, int> ShaderShading;
  bool SkipDraw = false; // nothing to draw at this render
};

#endif
