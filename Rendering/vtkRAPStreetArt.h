/**
 * @class   vtkRAPStreetArt
 * @brief   The illusion as an anamorphic ground painting, seen in 3D from one spot.
 *
 * vtkRAPStreetArt makes street art (the paper's Sect. 5, after Edgar
 * Mueller's "The Crevasse"): a RAP-textured surface painted on the ground in
 * perspective, so that from one viewing spot it seems to stand up out of (or
 * sink into) the ground and to move. Input port 0 is the surface, port 1 the
 * optional salient curves, as for vtkRAPIllusion.
 *
 * The scene, in metres (rapStreetArt.h): the painting is a GroundSize
 * rectangle (across x and along y, default 2 x 3) centred on the origin of
 * the ground z = 0; the eye stands EyeDistance (horizontally, default 4)
 * from its centre at EyeHeight (default 1.6), looking along EyeAzimuth
 * (degrees from +y, default 0: the rectangle's y = -L/2 edge is the near
 * one). The model stands on the eye's line of sight with its +Y up and its
 * +Z towards the eye (as rap-illusion's default camera sees it), tilted back
 * by ModelTilt degrees (default 0; 90 lays it face up), its lowest point at
 * ModelBase metres (default 0: standing on the ground; > 0 floats above it,
 * < 0 sinks into it, a pit), the largest side of its bounding box ModelSize
 * metres (default 0: the largest whose painting stays inside the rectangle),
 * moved along the line of sight so that its painting is centred.
 *
 * The illusion is rendered by the inner vtkRAPIllusion (GetIllusion(): the
 * field source, pattern, RAP size, enhancements and its ImageSize, the
 * eye's picture, are set there) through the eye's camera
 * (vtkRAPIllusion::SetUserCamera), so that the flow adjustment and the
 * background flow are those of the eye's view. That picture is projected
 * onto the rectangle (a homography of the ground plane, GetGroundToEye()),
 * giving output 0: the ground picture, top-down (x right, y up; row 0 the
 * near edge), PixelsPerMetre (default 200) on the ground, a vtkImageData in
 * metres (spacing 1 / PixelsPerMetre, the rectangle rounded to whole
 * pixels). Output 1 is the preview: the ground picture rendered on its
 * plane from the eye, at the eye picture's size, on a pavement-grey ground
 * under a pale sky, without the model: what visitors will see.
 * ComposeOnPhoto() lays the painting into a photograph of the site from
 * its four corners marked in the photo (OpenCV's findHomography).
 * WriteGround() writes the ground picture as PNG with its scale in the pHYs
 * chunk, or as paper-size sheets (rapScaledPNG.h).
 *
 * Errors and warnings as vtkRAPIllusion's: one vtkErrorMacro "<stage>:
 * <reason>" (GetFailedStage(), GetLastErrorText()), the stages "street art"
 * (the settings, naming the one that cannot work), "placement", the
 * illusion's own, "ground" and "preview". Warnings (GetWarningText()): a
 * model whose painting leaves the rectangle (ModelSize too large), and RAP
 * bands narrower than a ground pixel near the eye (PixelsPerMetre too low
 * for them to survive).
 *
 * @sa vtkRAPIllusion
 */
#ifndef vtkRAPStreetArt_h
#define vtkRAPStreetArt_h

#include "vtkImageAlgorithm.h"
#include "vtkRAPRenderingModule.h" // for export macro
#include "vtkSmartPointer.h"       // for vtkSmartPointer

#include <string> // for std::string

class vtkCamera;
class vtkMatrix4x4;
class vtkPolyData;
class vtkRAPIllusion;

class VTKRAPRENDERING_EXPORT vtkRAPStreetArt : public vtkImageAlgorithm
{
public:
  static vtkRAPStreetArt* New();
  vtkTypeMacro(vtkRAPStreetArt, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The eye: height and horizontal distance from the painting's centre, metres (1.6, 4). */
  vtkSetMacro(EyeHeight, double);
  vtkGetMacro(EyeHeight, double);
  vtkSetMacro(EyeDistance, double);
  vtkGetMacro(EyeDistance, double);
  ///@}

  ///@{
  /** The eye's direction of view, degrees from +y towards +x (default 0). */
  vtkSetMacro(EyeAzimuth, double);
  vtkGetMacro(EyeAzimuth, double);
  ///@}

  ///@{
  /** The painted rectangle, metres across (x) and along (y) (default 2 x 3). */
  vtkSetVector2Macro(GroundSize, double);
  vtkGetVector2Macro(GroundSize, double);
  ///@}

  ///@{
  /** Resolution of the ground picture, pixels per metre (default 200). */
  vtkSetMacro(PixelsPerMetre, double);
  vtkGetMacro(PixelsPerMetre, double);
  ///@}

  ///@{
  /**
   * The model: the largest side of its bounding box in metres (default 0:
   * fitted to the rectangle), the height of its lowest point (default 0),
   * its tilt back from standing, degrees (default 0).
   */
  vtkSetMacro(ModelSize, double);
  vtkGetMacro(ModelSize, double);
  vtkSetMacro(ModelBase, double);
  vtkGetMacro(ModelBase, double);
  vtkSetMacro(ModelTilt, double);
  vtkGetMacro(ModelTilt, double);
  ///@}

  ///@{
  /**
   * The user's salient curves (input port 1), as vtkRAPIllusion's; curves
   * given to GetIllusion() directly serve as well.
   */
  void SetCurvesConnection(vtkAlgorithmOutput* output);
  void SetCurvesData(vtkPolyData* curves);
  ///@}

  /** The inner illusion: every setting of the picture seen from the eye. */
  vtkRAPIllusion* GetIllusion();

  /** Modified also when a setting of the inner illusion changes. */
  vtkMTimeType GetMTime() override;

  ///@{
  /** The two outputs: the ground picture (port 0) and the preview (port 1). */
  vtkImageData* GetGroundPicture();
  vtkImageData* GetPreview();
  ///@}

  /** The illusion as the eye sees it (the inner vtkRAPIllusion's output, after Update). */
  vtkImageData* GetEyePicture();

  /** The eye's camera in ground metres (after Update). */
  vtkCamera* GetEyeCamera();

  /** Model coordinates to ground metres (after Update). */
  vtkMatrix4x4* GetModelToGround();

  /**
   * Ground picture pixels (i, j, 1) to the eye picture's pixels (x, y, w),
   * row major, both in VTK's row order (after Update).
   */
  void GetGroundToEye(double h[9]) const;

  /**
   * After Update: the share of the model's points painted inside the
   * rectangle, and the narrowest RAP band in ground pixels (where the ground
   * is seen largest, near the eye).
   */
  vtkGetMacro(PaintedShare, double);
  vtkGetMacro(NarrowestBand, double);

  /** The largest side of the model's bounding box as placed, metres (after Update). */
  vtkGetMacro(PlacedSize, double);

  /**
   * The ground picture laid into photo (RGB or RGBA, VTK's row order) with
   * its corners at photoCorners (photo pixels counted from the top-left
   * corner, x right and y down as in image editors: near-left, near-right,
   * far-right, far-left, 8 numbers). Returns the composite (held by this
   * object until the next call), or nullptr after an error.
   */
  vtkImageData* ComposeOnPhoto(vtkImageData* photo, const double photoCorners[8]);

  /**
   * The same from the camera that took the photo instead of marked corners:
   * camera in the scene's metres (position, focal point, view up, view
   * angle: the photo's vertical field of view), or nullptr for the eye's
   * own camera (GetEyeCamera(): a photo taken from the viewing spot with the
   * eye picture's field of view). The painting's corners are where that
   * camera sees them in a picture of the photo's size; a corner behind the
   * camera fails with the reason.
   */
  vtkImageData* ComposeOnPhotoFromCamera(vtkImageData* photo, vtkCamera* camera);

  ///@{
  /**
   * Writes the ground picture (after Update) as PNG with its pixels per
   * metre in the pHYs chunk; WriteGroundTiles writes it as sheets of paper
   * (millimetres, e.g. 210 x 297 for A4 portrait) named
   * <fileName>_r<row>_c<column>.png, row 1 at the far edge (rapScaledPNG.h).
   * 1 on success, 0 after an error.
   */
  int WriteGround(const char* fileName);
  int WriteGroundTiles(const char* fileName, double paperWidth, double paperHeight);
  ///@}

  ///@{
  /** The last update's error ("" after success), as vtkRAPIllusion's, and its warnings. */
  const char* GetFailedStage() const { return this->FailedStage.c_str(); }
  const char* GetLastErrorText() const { return this->LastErrorText.c_str(); }
  const char* GetWarningText() const { return this->WarningText.c_str(); }
  ///@}

  /** What in the current settings cannot work, naming the setting ("" when all can). */
  std::string GetSettingsError() const;

  vtkRAPStreetArt(const vtkRAPStreetArt&) = delete;
  void operator=(const vtkRAPStreetArt&) = delete;

protected:
  vtkRAPStreetArt();
  ~vtkRAPStreetArt() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /** Ground picture size in pixels for the current settings. */
  void GroundPixels(int& nx, int& ny) const;
  /** The placement, the eye's camera and the illusion's camera; false after Fail. */
  bool PlaceEye(vtkPolyData* surface);
  /** Renders output 1 from the eye; false after Fail. */
  bool RenderPreview(vtkImageData* ground, vtkImageData* preview);
  void Fail(const std::string& stage, const std::string& message);
  void Warn(const std::string& stage, const std::string& text);

  double EyeHeight;
  double EyeDistance;
  double EyeAzimuth;
  double GroundSize[2];
  double PixelsPerMetre;
  double ModelSize;
  double ModelBase;
  double ModelTilt;
  double PaintedShare;
  double NarrowestBand;
  double PlacedSize;
  double GroundToEye[9];

  vtkSmartPointer<vtkRAPIllusion> Illusion;
  vtkSmartPointer<vtkCamera> EyeCamera;
  vtkSmartPointer<vtkCamera> IllusionCamera; // EyeCamera in the model's coordinates
  vtkSmartPointer<vtkMatrix4x4> ModelToGround;
  vtkSmartPointer<vtkImageData> Composite;
  std::string FailedStage;
  std::string LastErrorText;
  std::string WarningText;

private:
  /** The settings and the input mesh checked; false after Fail. */
  bool CheckInput(vtkPolyData* surface);
  /** The illusion from the eye, its progress and warnings forwarded; nullptr after Fail. */
  vtkImageData* RunIllusion(vtkPolyData* surface, vtkPolyData* curves);
  /** Output 0 and NarrowestBand from the eye's picture (a warning when bands are too narrow). */
  void PaintGroundPicture(vtkImageData* eyePicture, vtkImageData* ground);
};

#endif
