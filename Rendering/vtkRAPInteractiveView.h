/**
 * @class   vtkRAPInteractiveView
 * @brief   A live illusion window: the whole picture of vtkRAPIllusion, made
 *          again for the view whenever the camera stops.
 *
 * vtkRAPInteractiveView shows a vtkRAPIllusion (GetIllusion(): give it the
 * surface and its settings) in the render window of a
 * vtkRenderWindowInteractor (SetInteractor()), with two ways of drawing:
 *
 * - while the user drags (between the interactor style's
 *   StartInteractionEvent and EndInteractionEvent: an orbit, pan or zoom,
 *   whatever the style does with the button), the last processed mesh drawn
 *   by a vtkRAPMapper on an actor in the window's renderer, as fast as a
 *   plain mapper: the tiles and the flow directions of the last stop, on a
 *   plain grey background;
 * - when the camera stops (the drag's EndInteractionEvent, 0.3 s after the
 *   last mouse-wheel step or window resize, a key, or UpdatePicture()), the
 *   illusion's cached update for the renderer's camera
 *   (vtkRAPIllusion::SetUserCamera) and the window's size: the
 *   view-dependent stages only (view, flow adjustment, render,
 *   enhancements; the field and the tiles are kept, see "Cached chain" in
 *   vtkRAPIllusion), whose full picture (background flow, shading, unsharp
 *   mask, LIC) then fills the window as the renderer's textured background,
 *   pixel for pixel, until the next drag starts. The first update
 *   (Initialize()) uses the illusion's own camera (View, turns, framing),
 *   which becomes the renderer's and the one that "reset view" goes back to.
 *
 * The interactor style is the caller's (vtkInteractorStyleTrackballCamera
 * orbits about the focal point, which keeps the tiles): the view observes
 * the interactor and the style it has when a button is pressed, so the
 * library needs no interaction module. A vtkInteractorStyleSwitch (VTK's
 * default) sends those events from the style it switches to, which the view
 * does not see: SetInteractor warns about it.
 *
 * The tiles keep their on-screen size through orbits (the distance to the
 * focal point does not change); a zoom re-tiles unless the illusion's
 * TileSizeTolerance allows the change (the view sets it to 1.5; the mapper
 * keeps the patterns within a factor sqrt(2) of RAPSize meanwhile), and the
 * RAP size keys always re-tile.
 *
 * Keys (the CharEvent of the interactor, taken before the style's own, so
 * that the trackball style's 'w', 's', 'p', 'r' and 'u' do not act; each
 * maps onto one vtkRAPIllusion setting, and the help overlay lists them with
 * their current values):
 *   b  background flow on/off (BackgroundFlow)
 *   s  shading none, phong, gooch (ShadingMode)
 *   l  LIC on/off (LIC)
 *   u  unsharp mask on/off (UnsharpMask)
 *   a  flow adjustment on/off (FlowAdjust)
 *   p  next pattern: circle, quad, nested, diamond (PatternType)
 *   +  (or =) RAP size x 1.25, -  RAP size / 1.25 (RAPSize)
 *   w  write the picture to SnapshotFileName (PNG)
 *   r  reset the view to the first update's camera
 *   c  curve mode on/off (see below)
 *   f  finish the curve being drawn (FinishCurve)
 *   x  delete the curve point under the mouse, else the last point of the
 *      curve being drawn (DeleteCurvePoint)
 *   v  save the edited curves to CurvesFileName (.vtp, SaveCurves)
 *   o  load curves from CurvesFileName (LoadCurves)
 *   h  help overlay on/off
 * and the style's own 'q' or 'e' to quit. HandleKey() does what a key does
 * (scripts and tests call it, or send CharEvent to the interactor).
 *
 * Curve mode (the paper's semi-automatic design: remove unwanted crest
 * lines, draw curves of one's own): the salient curves are drawn over the
 * picture (magenta; what the surface hides is left out, judged from the
 * surface's rap::ItemBuffer for the camera as the opposition measure judges
 * it; on an overlay renderer of layer 1 with the view's camera). Entering
 * it, the curves of the picture on screen (the illusion's
 * GetSalientCurves: its crest lines, or the user's curves) become
 * the edited curves (GetCurves(), in the input's coordinates), and the
 * illusion's field source becomes FIELD_CURVES with them as its curves input
 * from the first edit on (they stay when the mode ends). With the left
 * button:
 *   - the curve within CurvePickDistance pixels of the mouse on screen (4
 *     by default; the nearest, where the surface leaves it in sight) is
 *     highlighted (green, thicker), and a click removes it (RemoveCurve):
 *     what is highlighted is what a click removes, and nothing else is;
 *   - any other click on the surface adds a point to the curve being drawn
 *     (AddCurvePoint; orange): the points snap to the nearest surface vertex
 *     and are joined by the shortest paths along the surface's edges
 *     (vtkDijkstraGraphGeodesicPath), so the curve lies on the surface (a
 *     point on another piece of the surface than the curve's is refused,
 *     and a drag does not move a point there); 'f'
 *     finishes it; while one is being drawn, clicks near other curves add
 *     points rather than remove them, and a shift-click always adds one
 *     (nothing is highlighted while shift is held): on a surface dense with
 *     crest lines, a curve can start anywhere;
 *   - a drag that starts on a drawn curve's point moves it (on the
 *     surface), 'x' deletes it;
 *   - a drag that starts off the surface and off the curves orbits (the
 *     style's); the middle button and the wheel pan and zoom as usual.
 * Each edit of the curves (a removal, a finished curve, a moved or deleted
 * point of a finished curve, a load) updates the picture at once through
 * the illusion's cached chain: the curves changed, so the propagation (its
 * mesh structures kept), the orientation (its mesh structures kept too: the
 * view turns on vtkRAPIllusion's ReuseMesh, which keeps both), the flow
 * adjustment, the render and the enhancements run; the
 * view and the surface's structures are reused. The saved .vtp holds the curves
 * as polylines, which `rap-illusion --field curves:FILE` and LoadCurves read
 * back (drawn curves come back as plain polylines, without their points).
 *
 * The curves keep their places on the surface through the edits: the crest
 * lines' point arrays SurfaceEdge and SurfaceEdgeWeight (vtkRAPArrays: the
 * mesh edge a point lies on and where along it) stay on the curves that an
 * edit leaves, and a drawn curve's points, surface vertices, carry the same
 * encoding (the vertex id twice, weight 0). GetCurves() has both arrays
 * (ids -1 where a point's place is unknown: curves loaded without them),
 * and so does the saved .vtp. vtkTensorFieldPropagate and vtkRAPOrient then
 * take each segment's face from them instead of searching the surface for
 * every curve point (rap::ReadCurveLocations checks each against the mesh).
 * The curves' cell arrays stay with them too: a crest line that an edit
 * leaves keeps its CrestType, CrestStrength, CrestLength and CurveId (and a
 * loaded file's curves their own cell arrays), in GetCurves() and in the
 * saved .vtp; a drawn curve has zeros there (CrestType 0: no crest).
 *
 * Failures: a failed update (the surface covers no pixel, say) leaves the
 * mapper view on screen and puts the illusion's "<stage>: <reason>" on the
 * overlay's status line (GetStatusText()); UpdatePicture() returns false. VTK
 * prints nothing itself for the illusion's errors.
 *
 * From Python: Examples/Python/interactive_view.py; from the command line:
 * rap-illusion --interactive.
 *
 * @sa vtkRAPIllusion vtkRAPMapper
 */
#ifndef vtkRAPInteractiveView_h
#define vtkRAPInteractiveView_h

#include "vtkObject.h"
#include "vtkRAPRenderingModule.h" // for export macro
#include "vtkSmartPointer.h"       // for vtkSmartPointer

#include <string> // for std::string

class vtkImageData;
class vtkPolyData;
class vtkRAPIllusion;
class vtkRenderer;
class vtkRenderWindowInteractor;

class VTKRAPRENDERING_EXPORT vtkRAPInteractiveView : public vtkObject
{
public:
  static vtkRAPInteractiveView* New();
  vtkTypeMacro(vtkRAPInteractiveView, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The illusion the view shows (its input and settings are the caller's). */
  vtkRAPIllusion* GetIllusion();

  ///@{
  /**
   * The interactor whose render window shows the illusion. Setting it adds
   * the view's renderer to the window, and the curve mode's overlay renderer
   * on layer 1 (the window gets at least two layers), and observes the
   * interactor's events (buttons, mouse moves, wheel, keys, resizes,
   * timers); nullptr detaches.
   */
  void SetInteractor(vtkRenderWindowInteractor* interactor);
  vtkRenderWindowInteractor* GetInteractor();
  ///@}

  /**
   * The renderer (its active camera is the illusion's UserCamera after
   * Initialize); the style moves its camera.
   */
  vtkRenderer* GetRenderer();

  /**
   * The first update, with the illusion's own camera, and the first render;
   * false when it fails (see the class description).
   */
  bool Initialize();

  /**
   * The camera-stop update: the illusion for the renderer's camera and the
   * window's size, shown in the window (which is rendered); false when it
   * fails.
   */
  bool UpdatePicture();

  /** Back to the first update's camera, and UpdatePicture(). */
  bool ResetView();

  /**
   * Does what key does (see the class description); false for a key without
   * a binding.
   */
  bool HandleKey(char key);

  /** Writes the current picture as a PNG; false (with the reason in GetStatusText()) when it
   * cannot. */
  bool SaveSnapshot(const char* fileName);

  ///@{
  /** Where the 'w' key writes the picture (default "rap-view.png"). */
  vtkSetStringMacro(SnapshotFileName);
  vtkGetStringMacro(SnapshotFileName);
  ///@}

  ///@{
  /** Curve mode on or off (default off; the 'c' key, see the class description). */
  void SetCurveMode(bool on);
  vtkGetMacro(CurveMode, bool);
  ///@}

  /**
   * The edited curves, polylines in the input's coordinates: the kept
   * curves, then the finished drawn ones (the one being drawn is not among
   * them). Empty before curve mode was first entered.
   */
  vtkPolyData* GetCurves();

  /**
   * The cell of GetCurves() drawn within CurvePickDistance pixels of display
   * point (x, y) and not hidden by the surface (the nearest), or -1: the
   * curve a click there removes; curve mode only.
   */
  vtkIdType PickCurve(double x, double y);

  ///@{
  /**
   * How near (pixels on screen) the mouse must be to a curve for a click to
   * remove it (and for it to be highlighted); default 4. Farther clicks on
   * the surface draw. (A drawn curve's points are picked within 8 pixels.)
   */
  vtkSetClampMacro(CurvePickDistance, double, 0.5, 100.0);
  vtkGetMacro(CurvePickDistance, double);
  ///@}

  /** Removes cell `cell` of GetCurves() and updates the picture; false when there is none. */
  bool RemoveCurve(vtkIdType cell);

  /**
   * Adds the surface point under display point (x, y) to the curve being
   * drawn (starting one); false when the ray misses the surface, or when the
   * point is on another piece of the surface than the curve's (no path along
   * the surface joins them: the status line says so).
   */
  bool AddCurvePoint(double x, double y);

  /** Points of the curve being drawn (0 when none is). */
  int GetNumberOfDrawnPoints() const;

  /**
   * The curve being drawn becomes one of the curves (it needs two points);
   * the picture updates. False (status line says why) when there is none.
   */
  bool FinishCurve();

  /**
   * Deletes the drawn curves' point under the interactor's last event
   * position, else the last point of the curve being drawn; a finished curve
   * left with one point goes. False when there was no point to delete.
   */
  bool DeleteCurvePoint();

  ///@{
  /**
   * Write the edited curves as a .vtp of polylines (input's coordinates), and
   * read curves from one (they replace the edited curves, and the picture
   * updates); false with the reason on the status line.
   */
  bool SaveCurves(const char* fileName);
  bool LoadCurves(const char* fileName);
  ///@}

  ///@{
  /** Where the 'v' and 'o' keys save and load the curves (default "rap-curves.vtp"). */
  vtkSetStringMacro(CurvesFileName);
  vtkGetStringMacro(CurvesFileName);
  ///@}

  ///@{
  /** Whether the help overlay (key bindings and status line) shows (default on). */
  void SetShowHelp(bool show);
  vtkGetMacro(ShowHelp, bool);
  ///@}

  /** Whether the window shows the full picture (true) or the drag-time mapper view. */
  vtkGetMacro(ShowingPicture, bool);

  /** The picture on screen (the last successful update's; nullptr before one). */
  vtkImageData* GetPicture();

  /** The overlay's text: the key bindings with their current values. */
  std::string GetHelpText() const;

  /**
   * The overlay's status line: the stages the last update ran and how long
   * the illusion took (the window's render not counted), or its error.
   */
  const char* GetStatusText() const { return this->StatusText.c_str(); }

  /** Wall-clock seconds of the last UpdatePicture (the update and the window's render). */
  vtkGetMacro(LastUpdateSeconds, double);

  vtkRAPInteractiveView(const vtkRAPInteractiveView&) = delete;
  void operator=(const vtkRAPInteractiveView&) = delete;

protected:
  vtkRAPInteractiveView();
  ~vtkRAPInteractiveView() override;

  /** Drag time: the mapper view on screen instead of the picture. */
  void ShowMapperView();
  /** Rewrites the overlay from the settings and the status line. */
  void UpdateOverlay();
  /** Runs the illusion's update; false after setting StatusText to its error. */
  bool RunIllusion();
  /** The curve mode's handling of a mouse event; true when it took the event. */
  bool CurveEvent(unsigned long event, int x, int y);
  /** The curve editor's surface structures for the illusion's input; false without one. */
  bool PrepareCurves();
  /** Redraws the curve overlay (the kept curves' visible pieces too when all). */
  void RedrawCurves(bool all);
  /** The edited curves become the illusion's, and the picture updates. */
  void CurvesChanged();

  static void OnEvent(vtkObject* caller, unsigned long event, void* client, void* data);

  char* SnapshotFileName;
  char* CurvesFileName;
  bool ShowHelp;
  bool ShowingPicture;
  bool CurveMode;
  bool Initialized;
  double CurvePickDistance;
  double LastUpdateSeconds;
  std::string StatusText;
  struct vtkInternals;
  vtkInternals* Internals;

private:
  /** The curve mode's left press: grab a control point, remove a curve or add a point. */
  bool CurvePress(int x, int y, bool shift);
  /** The curve mode's mouse move: drag the grabbed control point, or highlight a curve. */
  bool CurveMove(int x, int y, bool shift);
  /** The curve mode's left release: a moved point of a finished curve changes the curves. */
  bool CurveRelease();
  /** Waits for the camera or the window to settle, with the mapper view on screen meanwhile. */
  void SettleLater();
};

#endif
