#include "vtkRAPInteractiveView.h"

#include "vtkRAPArrays.h"
#include "vtkRAPIllusion.h"
#include "vtkRAPMapper.h"
#include "vtkRAPPatternSource.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDijkstraGraphGeodesicPath.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkMatrix4x4.h"
#include "vtkImageData.h"
#include "vtkInteractorObserver.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPNGWriter.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTexture.h"
#include "vtkTimerLog.h"
#include "vtkWeakPointer.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include "rapItemBuffer.h"
#include "rapMessageObserver.h"
#include "rapOpposition.h"
#include "rapPolyData.h" // rap::SMPFor

#include <vtksys/SystemTools.hxx>

// The overlay's text needs VTK's FreeType text renderer, which programs
// would otherwise have to register themselves (vtk_module_autoinit).
#include "vtkAutoInit.h"
VTK_MODULE_INIT(vtkRenderingFreeType);

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkRAPInteractiveView);

namespace {
const char* OnOff(bool on)
{
  return on ? "on" : "off";
}

const char* ShadingName(int mode)
{
  return mode == vtkRAPMapper::NONE ? "none" : mode == vtkRAPMapper::GOOCH ? "gooch" : "phong";
}

// What the window does after a key's action: a new picture (a setting
// changed), a redraw (the overlay changed), or nothing (the action updated
// the picture itself, or had nothing to show).
enum class Then
{
  Update,
  Redraw,
  Nothing
};

// One key binding: the keys, what the help calls it, its current value (""
// for an action), what it does and what follows.
struct Binding
{
  const char* Keys;
  const char* Name;
  std::function<std::string(vtkRAPInteractiveView*)> Value;
  std::function<void(vtkRAPInteractiveView*)> Act;
  Then After = Then::Update;
  bool CurveModeOnly = false; // listed in the help while in curve mode only
};

void Toggle(vtkRAPIllusion* illusion,
  bool (vtkRAPIllusion::*get)(),
  void (vtkRAPIllusion::*set)(bool))
{
  (illusion->*set)(!(illusion->*get)());
}

// The bindings in the help's order: one home for what each key does and says.
const std::vector<Binding>& Bindings()
{
  using V = vtkRAPInteractiveView;
  static const std::vector<Binding> bindings = {
    { "b",
      "background flow",
      [](V* v) { return std::string(OnOff(v->GetIllusion()->GetBackgroundFlow())); },
      [](V* v) {
        Toggle(
          v->GetIllusion(), &vtkRAPIllusion::GetBackgroundFlow, &vtkRAPIllusion::SetBackgroundFlow);
      } },
    { "s",
      "shading",
      [](V* v) { return std::string(ShadingName(v->GetIllusion()->GetShadingMode())); },
      [](
        V* v) { v->GetIllusion()->SetShadingMode((v->GetIllusion()->GetShadingMode() + 1) % 3); } },
    { "l",
      "LIC",
      [](V* v) { return std::string(OnOff(v->GetIllusion()->GetLIC())); },
      [](V* v) { Toggle(v->GetIllusion(), &vtkRAPIllusion::GetLIC, &vtkRAPIllusion::SetLIC); } },
    { "u",
      "unsharp mask",
      [](V* v) { return std::string(OnOff(v->GetIllusion()->GetUnsharpMask())); },
      [](V* v) {
        Toggle(v->GetIllusion(), &vtkRAPIllusion::GetUnsharpMask, &vtkRAPIllusion::SetUnsharpMask);
      } },
    { "a",
      "flow adjustment",
      [](V* v) { return std::string(OnOff(v->GetIllusion()->GetFlowAdjust())); },
      [](V* v) {
        Toggle(v->GetIllusion(), &vtkRAPIllusion::GetFlowAdjust, &vtkRAPIllusion::SetFlowAdjust);
      } },
    { "p",
      "pattern",
      [](V* v) {
        return std::string(
          vtkRAPPatternSource::GetPatternTypeName(v->GetIllusion()->GetUsedPatternType()));
      },
      [](V* v) {
        v->GetIllusion()->SetPatternType(
          (v->GetIllusion()->GetUsedPatternType() + 1) % (vtkRAPPatternSource::DIAMOND + 1));
      } },
    { "+ -",
      "RAP size",
      [](V* v) {
        char text[32];
        std::snprintf(text, sizeof text, "%.0f px", v->GetIllusion()->GetRAPSize());
        return std::string(text);
      },
      nullptr }, // two keys: HandleKey
    { "w",
      "write PNG",
      [](V* v) { return std::string(v->GetSnapshotFileName() ? v->GetSnapshotFileName() : ""); },
      [](V* v) { v->SaveSnapshot(v->GetSnapshotFileName()); },
      Then::Redraw },
    { "r", "reset view", nullptr, [](V* v) { v->ResetView(); }, Then::Nothing },
    { "c",
      "curve mode",
      [](V* v) { return std::string(OnOff(v->GetCurveMode())); },
      [](V* v) { v->SetCurveMode(!v->GetCurveMode()); },
      Then::Redraw },
    { "f", "finish curve", nullptr, [](V* v) { v->FinishCurve(); }, Then::Nothing, true },
    { "x", "delete point", nullptr, [](V* v) { v->DeleteCurvePoint(); }, Then::Nothing, true },
    { "v",
      "save curves",
      [](V* v) { return std::string(v->GetCurvesFileName() ? v->GetCurvesFileName() : ""); },
      [](V* v) { v->SaveCurves(v->GetCurvesFileName()); },
      Then::Redraw },
    { "o",
      "load curves",
      nullptr,
      [](V* v) { v->LoadCurves(v->GetCurvesFileName()); },
      Then::Nothing },
    { "h", "help on/off", nullptr, [](V* v) { v->SetShowHelp(!v->GetShowHelp()); }, Then::Redraw },
    { "q", "quit", nullptr, nullptr }, // the style's own
  };
  return bindings;
}
}

namespace {
// How near (pixels) the mouse must come to a drawn curve's point to pick it
// (the curves' own distance is the view's CurvePickDistance).
const double kPickPixels = 8.0;

// Distance from p to the segment ab in the plane, and the parameter of the
// nearest point.
double SegmentDistance(const double p[2], const double a[2], const double b[2], double& t)
{
  const double d[2] = { b[0] - a[0], b[1] - a[1] };
  const double length2 = d[0] * d[0] + d[1] * d[1];
  t = length2 > 0.0 ? ((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / length2 : 0.0;
  t = std::min(1.0, std::max(0.0, t));
  const double q[2] = { a[0] + t * d[0] - p[0], a[1] + t * d[1] - p[1] };
  return std::sqrt(q[0] * q[0] + q[1] * q[1]);
}

// An overlay actor of the curve mode: lines (or points) in one colour.
void SetUpOverlay(vtkActor* actor, vtkPolyData* data, double r, double g, double b, double width)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  mapper->ScalarVisibilityOff();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetLineWidth(width);
  actor->GetProperty()->SetPointSize(width);
  actor->GetProperty()->RenderPointsAsSpheresOn();
  actor->PickableOff();
}

// The curve mode's state and geometry (see "Curve mode" in the header): the
// edited curves in the input's coordinates are the kept polylines (crest
// lines, loaded curves) and the drawn curves (control points on surface
// vertices joined by shortest paths along the surface's edges); the
// illusion's curves input is made of both (the curve being drawn only once
// it is finished). Picking projects the curves and the points through the
// overlay's camera and keeps what the surface does not hide, and a click
// finds the surface under it, both from the surface's rap::ItemBuffer for
// that camera.
struct vtkRAPCurveEditor
{
  // A point of a kept curve: where it is, and where on the surface (the
  // vtkRAPArrays SurfaceEdge encoding: the input points of the mesh edge it
  // lies on, the same id twice on a vertex, and the weight w along it; -1
  // ids where it is not known).
  struct CurvePoint
  {
    std::array<double, 3> X;
    vtkIdType Edge[2] = { -1, -1 };
    double Weight = 0.0;
  };
  using Polyline = std::vector<CurvePoint>;
  // A kept curve: its points, and its cell in KeptCellData, the cell data
  // of the curves the kept ones came from (crest lines' CrestType,
  // CrestStrength, ..., a loaded file's arrays); -1: a drawn curve, which
  // gets zeros.
  struct KeptCurve
  {
    Polyline Points;
    vtkIdType Cell = -1;
  };
  std::vector<KeptCurve> Kept;
  vtkNew<vtkCellData> KeptCellData;
  std::vector<std::vector<vtkIdType>> Controls; // of each drawn curve
  std::vector<std::vector<vtkIdType>> Paths;    // its surface vertices, in order
  bool Drawing = false;       // the last drawn curve is being drawn (not yet a curve)
  vtkNew<vtkPolyData> Curves; // the illusion's curves input in curve mode
  vtkIdType Hovered = -1;     // the cell of Curves under the mouse
  int MovingCurve = -1, MovingPoint = -1;
  bool Moved = false;
  // The surface (the illusion's input) as points and triangles, its edge
  // graph, and its item buffer for the overlay's camera (rap::ItemBuffer,
  // as the flow adjustment sees the picture: what shows at each pixel).
  vtkWeakPointer<vtkPolyData> Surface;
  vtkMTimeType SurfaceTime = 0;
  std::vector<Eigen::Vector3d> Points;
  std::vector<std::array<int, 3>> Triangles;
  vtkNew<vtkDijkstraGraphGeodesicPath> Geodesic;
  vtkNew<vtkPolyData> Edges; // the surface's polygon edges, the shortest paths' graph
  rap::ItemBuffer Buffer;
  std::vector<rap::ItemBuffer::ScreenPoint> Screen;
  Eigen::Matrix4d Matrix = Eigen::Matrix4d::Zero();
  int Size[2] = { 0, 0 };
  double Tolerance = 0.0; // NDC depth within which a point shows
  bool HaveBuffer = false;
  // The overlay: its own renderer on layer 1 with a copy of the view's
  // camera (clipping range fitted to the surface), so that the curves draw
  // over the picture.
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkPolyData> ShownCurves, ShownHover, ShownDrawn, ShownPoints;
  vtkNew<vtkActor> CurvesActor, HoverActor, DrawnActor, PointsActor;

  vtkRAPCurveEditor()
  {
    this->Renderer->SetLayer(1);
    this->Renderer->InteractiveOff();
    // Colours that none of the picture's (the bands, the background's
    // complements) come near.
    SetUpOverlay(this->CurvesActor, this->ShownCurves, 1.0, 0.1, 0.9, 2.0);
    SetUpOverlay(this->HoverActor, this->ShownHover, 0.1, 1.0, 0.1, 5.0);
    SetUpOverlay(this->DrawnActor, this->ShownDrawn, 1.0, 0.5, 0.0, 3.0);
    SetUpOverlay(this->PointsActor, this->ShownPoints, 1.0, 0.5, 0.0, 9.0);
    for (vtkActor* actor : { this->CurvesActor.Get(),
           this->HoverActor.Get(),
           this->DrawnActor.Get(),
           this->PointsActor.Get() })
    {
      this->Renderer->AddActor(actor);
    }
    this->Renderer->DrawOff();
    this->Geodesic->StopWhenEndReachedOn();
  }

  // The surface's structures, made again when the surface changed; false
  // when there is no surface with polygons.
  bool PrepareSurface(vtkPolyData* surface)
  {
    if (!surface || surface->GetNumberOfPolys() == 0)
    {
      return false;
    }
    if (this->Surface != surface || this->SurfaceTime != surface->GetMTime())
    {
      // The drawn curves are vertex ids of the old surface: the finished
      // ones become kept polylines (their points stay where they were), the
      // one being drawn is dropped, and nothing is hovered or moved. The
      // kept curves' surface locations were the old surface's: unknown now
      // (the propagation and the orientation snap them again).
      for (KeptCurve& curve : this->Kept)
      {
        for (CurvePoint& p : curve.Points)
        {
          p.Edge[0] = p.Edge[1] = -1;
        }
      }
      for (size_t j = 0; j < this->FinishedDrawn() && j < this->Paths.size(); ++j)
      {
        Polyline line;
        for (vtkIdType v : this->Paths[j])
        {
          if (v >= 0 && static_cast<size_t>(v) < this->Points.size())
          {
            CurvePoint p;
            p.X = { this->Points[v].x(), this->Points[v].y(), this->Points[v].z() };
            line.push_back(p);
          }
        }
        if (line.size() >= 2)
        {
          this->Kept.push_back({ line, -1 });
        }
      }
      this->Controls.clear();
      this->Paths.clear();
      this->Drawing = false;
      this->Hovered = -1;
      this->MovingCurve = this->MovingPoint = -1;
      this->Surface = surface;
      this->SurfaceTime = surface->GetMTime();
      this->Points.resize(surface->GetNumberOfPoints());
      for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
      {
        surface->GetPoint(i, this->Points[i].data());
      }
      this->Triangles.clear();
      vtkIdType count;
      const vtkIdType* ids;
      vtkCellArray* polys = surface->GetPolys();
      // The shortest paths run on the polygons' edges as lines:
      // vtkDijkstraGraphGeodesicPath (VTK 9.1) joins the points of
      // triangles, polygons and lines, not of quads, and the edges are the
      // surface's own for every polygon (no quad's diagonal).
      vtkNew<vtkCellArray> edges;
      for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
      {
        for (vtkIdType k = 2; k < count; ++k) // polygons fanned
        {
          this->Triangles.push_back(
            { static_cast<int>(ids[0]), static_cast<int>(ids[k - 1]), static_cast<int>(ids[k]) });
        }
        for (vtkIdType k = 0; k < count && count > 1; ++k)
        {
          const vtkIdType edge[2] = { ids[k], ids[(k + 1) % count] };
          edges->InsertNextCell(2, edge);
        }
      }
      this->Edges->Initialize();
      this->Edges->SetPoints(surface->GetPoints());
      this->Edges->SetLines(edges);
      this->Geodesic->SetInputData(this->Edges);
      this->HaveBuffer = false;
    }
    return true;
  }

  // The overlay's camera is the view's, its clipping range fitted to the
  // surface; with buffer, the item buffer is made again when the projection
  // changed (not for every frame of a drag).
  void SyncCamera(vtkCamera* view, bool buffer = true)
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(view->GetPosition());
    camera->SetFocalPoint(view->GetFocalPoint());
    camera->SetViewUp(view->GetViewUp());
    camera->SetViewAngle(view->GetViewAngle());
    camera->SetParallelProjection(view->GetParallelProjection());
    camera->SetParallelScale(view->GetParallelScale());
    if (!this->Surface)
    {
      return;
    }
    this->Renderer->ResetCameraClippingRange(this->Surface->GetBounds());
    const int* size = this->Renderer->GetSize();
    if (!buffer || size[0] < 1 || size[1] < 1)
    {
      return;
    }
    vtkMatrix4x4* m =
      camera->GetCompositeProjectionTransformMatrix(static_cast<double>(size[0]) / size[1], -1, 1);
    const Eigen::Matrix4d matrix = rap::ItemBuffer::Matrix(m->GetData());
    if (this->HaveBuffer && matrix == this->Matrix && size[0] == this->Size[0] &&
        size[1] == this->Size[1])
    {
      return;
    }
    this->Matrix = matrix;
    this->Size[0] = size[0];
    this->Size[1] = size[1];
    this->Screen = rap::ItemBuffer::Project(this->Points, matrix, size[0], size[1]);
    this->Buffer.Rasterize(size[0], size[1], this->Screen, this->Triangles, rap::SMPFor);
    // The opposition measure's tolerance (rap::MeasureOpposition).
    this->Tolerance =
      rap::OppositionOptions().DepthTolerance * std::max(rap::DepthRange(this->Buffer), 1e-6);
    this->HaveBuffer = true;
  }

  bool ToDisplay(const double p[3], double d[2]) const
  {
    const rap::ItemBuffer::ScreenPoint s = rap::ItemBuffer::ProjectPoint(
      Eigen::Vector3d(p[0], p[1], p[2]), this->Matrix, this->Size[0], this->Size[1]);
    d[0] = s.Position.x();
    d[1] = s.Position.y();
    return s.Valid;
  }

  // The surface vertex shown at display point (x, y): the corner of the
  // triangle there nearest to it on screen.
  bool HitSurface(double x, double y, vtkIdType& vertex) const
  {
    const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y));
    if (!this->HaveBuffer || i < 0 || j < 0 || i >= this->Buffer.Width() ||
        j >= this->Buffer.Height() || this->Buffer.Item(i, j) < 0)
    {
      return false;
    }
    double best = VTK_DOUBLE_MAX;
    for (int corner : this->Triangles[this->Buffer.Item(i, j)])
    {
      const Eigen::Vector3d& s = this->Screen[corner].Position;
      const double d2 = (s.x() - x) * (s.x() - x) + (s.y() - y) * (s.y() - y);
      if (d2 < best)
      {
        best = d2;
        vertex = corner;
      }
    }
    return true;
  }

  // Whether the surface leaves p (on or near it) in sight: no pixel about
  // it shows the surface nearer by more than the opposition measure's depth
  // tolerance.
  bool Visible(const double p[3]) const
  {
    const rap::ItemBuffer::ScreenPoint s = rap::ItemBuffer::ProjectPoint(
      Eigen::Vector3d(p[0], p[1], p[2]), this->Matrix, this->Size[0], this->Size[1]);
    const int x = static_cast<int>(std::floor(s.Position.x())),
              y = static_cast<int>(std::floor(s.Position.y()));
    if (!this->HaveBuffer || !s.Valid || x < 0 || y < 0 || x >= this->Buffer.Width() ||
        y >= this->Buffer.Height())
    {
      return false;
    }
    float nearest = std::numeric_limits<float>::infinity();
    for (int j = std::max(0, y - 1); j <= std::min(this->Buffer.Height() - 1, y + 1); ++j)
    {
      for (int i = std::max(0, x - 1); i <= std::min(this->Buffer.Width() - 1, x + 1); ++i)
      {
        nearest = std::min(nearest, this->Buffer.Depth(i, j));
      }
    }
    return s.Position.z() <= nearest + this->Tolerance;
  }

  // The visible cell of lines nearest to (x, y) within reach pixels, or -1.
  vtkIdType PickLine(vtkPolyData* lines, double x, double y, double reach)
  {
    if (!this->Surface || !lines->GetLines())
    {
      return -1;
    }
    struct Candidate
    {
      double Distance;
      vtkIdType Cell;
      double Point[3];
    };
    std::vector<Candidate> candidates;
    const double mouse[2] = { x, y };
    vtkIdType count;
    const vtkIdType* ids;
    vtkCellArray* cells = lines->GetLines();
    vtkIdType cell = 0;
    for (cells->InitTraversal(); cells->GetNextCell(count, ids); ++cell)
    {
      double a[3], b[3], da[2], db[2];
      for (vtkIdType i = 0; i + 1 < count; ++i)
      {
        lines->GetPoint(ids[i], a);
        lines->GetPoint(ids[i + 1], b);
        if (!this->ToDisplay(a, da) || !this->ToDisplay(b, db))
        {
          continue;
        }
        double t;
        const double distance = SegmentDistance(mouse, da, db, t);
        if (distance <= reach)
        {
          Candidate c{ distance, cell, { 0.0, 0.0, 0.0 } };
          for (int k = 0; k < 3; ++k)
          {
            c.Point[k] = a[k] + t * (b[k] - a[k]);
          }
          candidates.push_back(c);
        }
      }
    }
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& p, const Candidate& q) {
      return p.Distance < q.Distance;
    });
    for (const Candidate& c : candidates)
    {
      if (this->Visible(c.Point))
      {
        return c.Cell;
      }
    }
    return -1;
  }

  // The visible control point nearest to (x, y) within kPickPixels.
  bool PickControl(double x, double y, int& curve, int& point)
  {
    double best = kPickPixels;
    curve = point = -1;
    for (size_t j = 0; j < this->Controls.size() && this->Surface; ++j)
    {
      for (size_t i = 0; i < this->Controls[j].size(); ++i)
      {
        double p[3], d[2];
        this->Surface->GetPoint(this->Controls[j][i], p);
        if (this->ToDisplay(p, d))
        {
          const double distance = std::hypot(d[0] - x, d[1] - y);
          if (distance <= best && this->Visible(p))
          {
            best = distance;
            curve = static_cast<int>(j);
            point = static_cast<int>(i);
          }
        }
      }
    }
    return curve >= 0;
  }

  // Drawn curve j's path: the shortest paths along the surface's edges
  // between its successive control points; false when two of them are on
  // different pieces of the surface (joined by a straight chord then, which
  // the propagation would reject as leaving the surface: the callers undo
  // the point that made it).
  bool MakePath(size_t j)
  {
    bool joined = true;
    std::vector<vtkIdType>& path = this->Paths[j];
    const std::vector<vtkIdType>& controls = this->Controls[j];
    path.clear();
    for (size_t i = 0; i < controls.size(); ++i)
    {
      if (i == 0 || controls[i] == controls[i - 1])
      {
        if (i == 0)
        {
          path.push_back(controls[0]);
        }
        continue;
      }
      this->Geodesic->SetStartVertex(controls[i - 1]);
      this->Geodesic->SetEndVertex(controls[i]);
      this->Geodesic->Update();
      vtkIdList* ids = this->Geodesic->GetIdList(); // from the end vertex back to the start
      std::vector<vtkIdType> leg(ids->GetPointer(0), ids->GetPointer(0) + ids->GetNumberOfIds());
      if (!leg.empty() && leg.front() != controls[i - 1])
      {
        std::reverse(leg.begin(), leg.end());
      }
      if (leg.size() < 2 || leg.front() != controls[i - 1] || leg.back() != controls[i])
      {
        leg = { controls[i - 1], controls[i] }; // another piece of the surface: a straight chord
        joined = false;
      }
      path.insert(path.end(), leg.begin() + 1, leg.end());
    }
    return joined;
  }

  // Number of drawn curves that are curves (the one being drawn is not).
  size_t FinishedDrawn() const { return this->Controls.size() - (this->Drawing ? 1 : 0); }

  // The polylines of curves become the kept curves (replacing them), with
  // the surface locations their points carry (vtkRAPArrays' SurfaceEdge and
  // SurfaceEdgeWeight: crest lines, curves saved by the view) when the
  // arrays have their contract's shape; nothing is drawn or moved after.
  void KeepCurves(vtkPolyData* curves)
  {
    this->Kept.clear();
    this->KeptCellData->Initialize();
    this->Controls.clear();
    this->Paths.clear();
    this->Drawing = false;
    this->MovingCurve = this->MovingPoint = -1;
    if (!curves || !curves->GetLines())
    {
      return;
    }
    // Locations in another shape are not used (the stages then snap).
    std::string why;
    vtkDataArray* edges = vtkRAPArrays::Find(curves, vtkRAPArrays::SURFACE_EDGE, nullptr, why);
    vtkDataArray* weights =
      vtkRAPArrays::Find(curves, vtkRAPArrays::SURFACE_EDGE_WEIGHT, nullptr, why);
    if (!edges || !weights)
    {
      edges = weights = nullptr;
    }
    this->KeptCellData->DeepCopy(curves->GetCellData());
    vtkIdType count;
    const vtkIdType* ids;
    vtkCellArray* lines = curves->GetLines();
    vtkIdType cell = curves->GetNumberOfVerts(); // the lines' cells follow the vertices'
    for (lines->InitTraversal(); lines->GetNextCell(count, ids); ++cell)
    {
      Polyline line(count);
      for (vtkIdType i = 0; i < count; ++i)
      {
        curves->GetPoint(ids[i], line[i].X.data());
        if (edges)
        {
          // (Ids that are no points of the surface, or a point away from
          // its location, are found out by rap::ReadCurveLocations.)
          line[i].Edge[0] = static_cast<vtkIdType>(edges->GetComponent(ids[i], 0));
          line[i].Edge[1] = static_cast<vtkIdType>(edges->GetComponent(ids[i], 1));
          line[i].Weight = weights->GetComponent(ids[i], 0);
        }
      }
      this->Kept.push_back({ line, cell });
    }
  }

  // The illusion's curves input from the kept and the finished drawn curves
  // (cells in that order), with their points' surface locations (vtkRAPArrays
  // SurfaceEdge and SurfaceEdgeWeight, as vtkCrestLines writes them) where
  // any is known: the kept curves' own, and the drawn curves' vertices (id
  // twice, weight 0), so that the propagation and the orientation take the
  // curves' faces from them rather than search the surface for every point.
  void MakeCurves()
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> lines;
    vtkNew<vtkIdTypeArray> edges;
    edges->SetName(vtkRAPArrays::GetName(vtkRAPArrays::SURFACE_EDGE));
    edges->SetNumberOfComponents(2);
    vtkNew<vtkDoubleArray> weights;
    weights->SetName(vtkRAPArrays::GetName(vtkRAPArrays::SURFACE_EDGE_WEIGHT));
    bool located = false;
    auto add = [&](const double x[3], vtkIdType a, vtkIdType b, double w) {
      lines->InsertCellPoint(points->InsertNextPoint(x));
      const vtkIdType edge[2] = { a, b };
      edges->InsertNextTypedTuple(edge);
      weights->InsertNextValue(w);
      located = located || a >= 0;
    };
    for (const KeptCurve& curve : this->Kept)
    {
      lines->InsertNextCell(static_cast<int>(curve.Points.size()));
      for (const CurvePoint& p : curve.Points)
      {
        add(p.X.data(), p.Edge[0], p.Edge[1], p.Weight);
      }
    }
    for (size_t j = 0; j < this->FinishedDrawn(); ++j)
    {
      lines->InsertNextCell(static_cast<int>(this->Paths[j].size()));
      for (vtkIdType id : this->Paths[j])
      {
        add(this->Surface->GetPoint(id), id, id, 0.0);
      }
    }
    this->Curves->Initialize();
    this->Curves->SetPoints(points);
    this->Curves->SetLines(lines);
    // The kept curves' cell data come with them (zeros for drawn curves).
    if (this->KeptCellData->GetNumberOfArrays() > 0)
    {
      vtkCellData* data = this->Curves->GetCellData();
      data->CopyAllocate(this->KeptCellData, lines->GetNumberOfCells());
      vtkIdType cell = 0;
      for (const KeptCurve& curve : this->Kept)
      {
        if (curve.Cell >= 0)
        {
          data->CopyData(this->KeptCellData, curve.Cell, cell);
        }
        else
        {
          data->NullData(cell);
        }
        ++cell;
      }
      for (; cell < lines->GetNumberOfCells(); ++cell)
      {
        data->NullData(cell);
      }
    }
    if (located)
    {
      this->Curves->GetPointData()->AddArray(edges);
      this->Curves->GetPointData()->AddArray(weights);
    }
    this->Curves->Modified();
    this->Hovered = -1;
  }

  // The visible pieces of polylines (cells of lines; only cell `only` when
  // it is >= 0) as two-point lines in shown.
  void ShowVisible(vtkPolyData* lines, vtkIdType only, vtkPolyData* shown)
  {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> cells;
    vtkCellArray* source = lines->GetLines();
    vtkIdType count;
    const vtkIdType* ids;
    vtkIdType cell = 0;
    for (source->InitTraversal(); source && source->GetNextCell(count, ids); ++cell)
    {
      if (only >= 0 && cell != only)
      {
        continue;
      }
      double a[3], b[3], mid[3];
      for (vtkIdType i = 0; i + 1 < count; ++i)
      {
        lines->GetPoint(ids[i], a);
        lines->GetPoint(ids[i + 1], b);
        for (int k = 0; k < 3; ++k)
        {
          mid[k] = 0.5 * (a[k] + b[k]);
        }
        if (this->Visible(mid))
        {
          cells->InsertNextCell(2);
          cells->InsertCellPoint(points->InsertNextPoint(a));
          cells->InsertCellPoint(points->InsertNextPoint(b));
        }
      }
    }
    shown->Initialize();
    shown->SetPoints(points);
    shown->SetLines(cells);
  }

  // The overlay's geometry for the current camera (the kept curves too when all).
  void Show(bool curveMode, bool all)
  {
    for (vtkActor* actor : { this->CurvesActor.Get(),
           this->HoverActor.Get(),
           this->DrawnActor.Get(),
           this->PointsActor.Get() })
    {
      actor->SetVisibility(curveMode && this->Surface);
    }
    this->Renderer->SetDraw(curveMode && this->Surface);
    if (!curveMode || !this->Surface)
    {
      return;
    }
    if (all)
    {
      this->ShowVisible(this->Curves, -1, this->ShownCurves);
    }
    if (this->Hovered >= 0)
    {
      this->ShowVisible(this->Curves, this->Hovered, this->ShownHover);
    }
    else
    {
      this->ShownHover->Initialize();
    }
    vtkNew<vtkPolyData> drawing;
    vtkNew<vtkPoints> points, controlPoints;
    vtkNew<vtkCellArray> line, verts;
    if (this->Drawing && !this->Paths.empty())
    {
      line->InsertNextCell(static_cast<int>(this->Paths.back().size()));
      for (vtkIdType id : this->Paths.back())
      {
        line->InsertCellPoint(points->InsertNextPoint(this->Surface->GetPoint(id)));
      }
    }
    drawing->SetPoints(points);
    drawing->SetLines(line);
    this->ShowVisible(drawing, -1, this->ShownDrawn);
    for (const auto& controls : this->Controls)
    {
      for (vtkIdType id : controls)
      {
        if (this->Visible(this->Surface->GetPoint(id)))
        {
          verts->InsertNextCell(1);
          verts->InsertCellPoint(controlPoints->InsertNextPoint(this->Surface->GetPoint(id)));
        }
      }
    }
    this->ShownPoints->Initialize();
    this->ShownPoints->SetPoints(controlPoints);
    this->ShownPoints->SetVerts(verts);
  }
};
}

struct vtkRAPInteractiveView::vtkInternals
{
  vtkRAPCurveEditor Editor;
  vtkNew<vtkRAPIllusion> Illusion;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRAPMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkTexture> Texture;
  vtkNew<vtkImageData> Picture;
  vtkNew<vtkTextActor> Help;
  vtkNew<vtkCamera> HomeCamera;
  vtkNew<vtkCallbackCommand> Command;
  // Weak: in Python the interactor may go before the view.
  vtkWeakPointer<vtkRenderWindowInteractor> Interactor;
  std::vector<std::pair<vtkWeakPointer<vtkObject>, unsigned long>> Observed;
  int StopTimer = 0; // a wheel zoom or a resize: the picture once it settles
  bool HavePicture = false;
  bool Dragging = false;
  bool WheelStep = false;
  // The interactor's style, whose Start/EndInteractionEvent mark a drag.
  vtkWeakPointer<vtkInteractorObserver> Style;
  unsigned long StyleObservers[2] = { 0, 0 };

  // Observe the interactor's current style (the caller may change it).
  void AttachStyle()
  {
    vtkInteractorObserver* style =
      this->Interactor ? this->Interactor->GetInteractorStyle() : nullptr;
    if (style == this->Style.GetPointer())
    {
      return;
    }
    this->DetachStyle();
    this->Style = style;
    if (style)
    {
      this->StyleObservers[0] =
        style->AddObserver(vtkCommand::StartInteractionEvent, this->Command, 0.0f);
      this->StyleObservers[1] =
        style->AddObserver(vtkCommand::EndInteractionEvent, this->Command, 0.0f);
    }
  }
  void DetachStyle()
  {
    if (this->Style)
    {
      this->Style->RemoveObserver(this->StyleObservers[0]);
      this->Style->RemoveObserver(this->StyleObservers[1]);
    }
    this->Style = nullptr;
  }

  void Forget()
  {
    this->DetachStyle();
    for (const auto& entry : this->Observed)
    {
      if (entry.first)
      {
        entry.first->RemoveObserver(entry.second);
      }
    }
    this->Observed.clear();
  }
  void Observe(vtkObject* object, unsigned long event, float priority)
  {
    this->Observed.emplace_back(
      vtkWeakPointer<vtkObject>(object), object->AddObserver(event, this->Command, priority));
  }
};

vtkRAPInteractiveView::vtkRAPInteractiveView()
  : SnapshotFileName(nullptr)
  , CurvesFileName(nullptr)
  , ShowHelp(true)
  , ShowingPicture(false)
  , CurveMode(false)
  , Initialized(false)
  , CurvePickDistance(4.0)
  , LastUpdateSeconds(0.0)
  , Internals(new vtkInternals)
{
  vtkInternals* I = this->Internals;
  this->SetSnapshotFileName("rap-view.png");
  this->SetCurvesFileName("rap-curves.vtp");
  // Zooms within a factor 1.5 keep the tiles (the mapper keeps the patterns
  // within a factor sqrt(2) of the RAP size on screen meanwhile).
  I->Illusion->SetTileSizeTolerance(1.5);
  // A curve edit re-runs the propagation and the orientation on the same
  // surface: their mesh structures are kept.
  I->Illusion->ReuseMeshOn();
  // The drag-time view: the illusion's own scene (mid-grey, no specular).
  I->Renderer->SetBackground(0.5, 0.5, 0.5);
  I->Actor->SetMapper(I->Mapper);
  I->Actor->GetProperty()->SetSpecular(0.0);
  I->Actor->VisibilityOff();
  I->Renderer->AddActor(I->Actor);
  // The picture fills the viewport texel for texel (same size, no filtering).
  I->Texture->InterpolateOff();
  I->Texture->SetInputData(I->Picture);
  I->Renderer->SetBackgroundTexture(I->Texture);
  I->Help->GetTextProperty()->SetFontFamilyToCourier();
  I->Help->GetTextProperty()->SetFontSize(14);
  I->Help->GetTextProperty()->SetColor(1.0, 1.0, 1.0);
  I->Help->GetTextProperty()->SetBackgroundColor(0.0, 0.0, 0.0);
  I->Help->GetTextProperty()->SetBackgroundOpacity(0.6);
  I->Help->SetDisplayPosition(8, 8);
  I->Renderer->AddActor2D(I->Help);
  I->Command->SetClientData(this);
  I->Command->SetCallback(&vtkRAPInteractiveView::OnEvent);
}

vtkRAPInteractiveView::~vtkRAPInteractiveView()
{
  this->SetInteractor(nullptr);
  delete this->Internals;
  this->SetSnapshotFileName(nullptr);
  this->SetCurvesFileName(nullptr);
}

vtkRAPIllusion* vtkRAPInteractiveView::GetIllusion()
{
  return this->Internals->Illusion;
}

vtkRenderer* vtkRAPInteractiveView::GetRenderer()
{
  return this->Internals->Renderer;
}

vtkRenderWindowInteractor* vtkRAPInteractiveView::GetInteractor()
{
  return this->Internals->Interactor;
}

vtkImageData* vtkRAPInteractiveView::GetPicture()
{
  return this->Internals->HavePicture ? this->Internals->Picture.Get() : nullptr;
}

void vtkRAPInteractiveView::SetInteractor(vtkRenderWindowInteractor* interactor)
{
  vtkInternals* I = this->Internals;
  if (I->Interactor == interactor)
  {
    return;
  }
  I->Forget();
  if (I->Interactor && I->Interactor->GetRenderWindow())
  {
    I->Interactor->GetRenderWindow()->RemoveRenderer(I->Renderer);
    I->Interactor->GetRenderWindow()->RemoveRenderer(I->Editor.Renderer);
  }
  I->Interactor = interactor;
  if (interactor)
  {
    if (vtkRenderWindow* window = interactor->GetRenderWindow())
    {
      window->AddRenderer(I->Renderer);
      // The curve mode's overlay draws over the picture, on its own layer.
      window->SetNumberOfLayers(std::max(window->GetNumberOfLayers(), 2));
      window->AddRenderer(I->Editor.Renderer);
    }
    I->Observe(I->Editor.Renderer, vtkCommand::StartEvent, 0.0f);
    // Before the style's own handling (priority 0): the keys, which the
    // view's keys then do not reach, and the buttons and the wheel, which
    // tell which style acts (the style's StartInteractionEvent and
    // EndInteractionEvent mark a drag: a dragging style takes the mouse
    // events for itself until the button's release).
    for (unsigned long event : { vtkCommand::CharEvent,
           vtkCommand::LeftButtonPressEvent,
           vtkCommand::LeftButtonReleaseEvent,
           vtkCommand::MouseMoveEvent,
           vtkCommand::MiddleButtonPressEvent,
           vtkCommand::RightButtonPressEvent,
           vtkCommand::MouseWheelForwardEvent,
           vtkCommand::MouseWheelBackwardEvent })
    {
      I->Observe(interactor, event, 1.0f);
    }
    I->Observe(interactor, vtkCommand::ConfigureEvent, 0.0f);
    I->Observe(interactor, vtkCommand::TimerEvent, 0.0f);
    I->AttachStyle();
    if (I->Style && I->Style->IsA("vtkInteractorStyleSwitchBase"))
    {
      vtkWarningMacro(<< "the interactor's style is a style switch, whose drags the view does "
                         "not see (they come from the style it switches to): give the "
                         "interactor a vtkInteractorStyleTrackballCamera before SetInteractor");
    }
  }
  this->Modified();
}

void vtkRAPInteractiveView::OnEvent(vtkObject*, unsigned long event, void* client, void*)
{
  auto* self = static_cast<vtkRAPInteractiveView*>(client);
  vtkInternals* I = self->Internals;
  vtkRenderWindowInteractor* interactor = I->Interactor;
  if (!interactor)
  {
    return;
  }
  if (event == vtkCommand::StartEvent) // the overlay's render
  {
    I->Editor.SyncCamera(I->Renderer->GetActiveCamera(), false);
    return;
  }
  const int* position = interactor->GetEventPosition();
  if (self->CurveMode && self->CurveEvent(event, position[0], position[1]))
  {
    I->Command->SetAbortFlag(1); // the curve mode's, not the style's
    return;
  }
  switch (event)
  {
    case vtkCommand::LeftButtonPressEvent:
    case vtkCommand::MiddleButtonPressEvent:
    case vtkCommand::RightButtonPressEvent:
      I->AttachStyle();
      I->WheelStep = false;
      break;
    case vtkCommand::MouseWheelForwardEvent:
    case vtkCommand::MouseWheelBackwardEvent:
      I->AttachStyle();
      I->WheelStep = true;
      break;
    case vtkCommand::StartInteractionEvent:
      // The style draws the mapper view while the camera moves.
      I->Dragging = !I->WheelStep;
      self->ShowMapperView();
      break;
    case vtkCommand::EndInteractionEvent:
      // The style renders the window after this event.
      I->Dragging = false;
      if (I->WheelStep)
      {
        I->WheelStep = false;
        self->SettleLater(); // a wheel turns in steps: the picture once they stop
      }
      else
      {
        self->UpdatePicture();
      }
      break;
    case vtkCommand::CharEvent:
      if (self->HandleKey(interactor->GetKeyCode()))
      {
        I->Command->SetAbortFlag(1); // the style's 'w', 's', 'p', 'r', 'u' are not ours
      }
      break;
    case vtkCommand::ConfigureEvent: {
      const int* size = I->Renderer->GetSize();
      int dims[3];
      I->Picture->GetDimensions(dims);
      if (self->Initialized && (!I->HavePicture || size[0] != dims[0] || size[1] != dims[1]))
      {
        self->SettleLater();
      }
      break;
    }
    case vtkCommand::TimerEvent:
      if (I->StopTimer && interactor->GetTimerEventId() == I->StopTimer)
      {
        I->StopTimer = 0;
        if (!I->Dragging)
        {
          self->UpdatePicture();
        }
      }
      break;
    default:
      break;
  }
}

void vtkRAPInteractiveView::SettleLater()
{
  vtkInternals* I = this->Internals;
  this->ShowMapperView();
  if (I->StopTimer)
  {
    I->Interactor->DestroyTimer(I->StopTimer);
  }
  I->StopTimer = I->Interactor->CreateOneShotTimer(300);
}

void vtkRAPInteractiveView::ShowMapperView()
{
  vtkInternals* I = this->Internals;
  I->Renderer->TexturedBackgroundOff();
  I->Actor->SetVisibility(I->Mapper->GetInput() != nullptr);
  I->Renderer->ResetCameraClippingRange();
  this->ShowingPicture = false;
}

bool vtkRAPInteractiveView::CurveEvent(unsigned long event, int x, int y)
{
  vtkRenderWindowInteractor* interactor = this->Internals->Interactor;
  const bool shift = interactor && interactor->GetShiftKey();
  switch (event)
  {
    case vtkCommand::LeftButtonPressEvent:
      return this->CurvePress(x, y, shift);
    case vtkCommand::MouseMoveEvent:
      return this->CurveMove(x, y, shift);
    case vtkCommand::LeftButtonReleaseEvent:
      return this->CurveRelease();
    default:
      return false;
  }
}

bool vtkRAPInteractiveView::CurvePress(int x, int y, bool shift)
{
  vtkRAPCurveEditor& E = this->Internals->Editor;
  if (!this->Initialized || !this->PrepareCurves())
  {
    return false;
  }
  E.SyncCamera(this->Internals->Renderer->GetActiveCamera());
  int curve, point;
  if (E.PickControl(x, y, curve, point))
  {
    E.MovingCurve = curve; // a drag moves it, until the release
    E.MovingPoint = point;
    E.Moved = false;
    return true;
  }
  // A click within CurvePickDistance of a curve (the one highlighted)
  // removes it, unless a curve is being drawn or shift is held; any
  // other click on the surface adds a point.
  if (!E.Drawing && !shift)
  {
    const vtkIdType picked = E.PickLine(E.Curves, x, y, this->CurvePickDistance);
    if (picked >= 0)
    {
      this->RemoveCurve(picked);
      return true;
    }
  }
  // On the surface: a point of the curve being drawn (or refused, on
  // another piece); off it the style orbits.
  vtkIdType vertex;
  return this->AddCurvePoint(x, y) || E.HitSurface(x, y, vertex);
}

bool vtkRAPInteractiveView::CurveMove(int x, int y, bool shift)
{
  vtkRAPCurveEditor& E = this->Internals->Editor;
  // A key may have changed the curves during the drag (o, x, a removal).
  if (E.MovingCurve >= 0 &&
    (static_cast<size_t>(E.MovingCurve) >= E.Controls.size() || E.MovingPoint < 0 ||
      static_cast<size_t>(E.MovingPoint) >= E.Controls[E.MovingCurve].size()))
  {
    E.MovingCurve = E.MovingPoint = -1;
  }
  if (E.MovingCurve >= 0)
  {
    vtkIdType vertex;
    E.SyncCamera(this->Internals->Renderer->GetActiveCamera());
    vtkIdType& moving = E.Controls[E.MovingCurve][E.MovingPoint];
    if (E.HitSurface(x, y, vertex) && vertex != moving)
    {
      const vtkIdType from = moving;
      moving = vertex;
      if (E.MakePath(E.MovingCurve))
      {
        E.Moved = true;
      }
      else // not onto another piece of the surface
      {
        moving = from;
        E.MakePath(E.MovingCurve);
      }
      this->RedrawCurves(false);
    }
    return true;
  }
  if (!this->Internals->Dragging && !E.Drawing && this->Initialized && E.Surface)
  {
    E.SyncCamera(this->Internals->Renderer->GetActiveCamera());
    // Highlighted is what a click would remove.
    const vtkIdType hovered = shift ? -1 : E.PickLine(E.Curves, x, y, this->CurvePickDistance);
    if (hovered != E.Hovered)
    {
      E.Hovered = hovered; // highlighted: a click removes it
      this->RedrawCurves(false);
    }
  }
  return false; // the style's drags go on
}

bool vtkRAPInteractiveView::CurveRelease()
{
  vtkRAPCurveEditor& E = this->Internals->Editor;
  if (E.MovingCurve < 0)
  {
    return false;
  }
  const bool finished = static_cast<size_t>(E.MovingCurve) < E.FinishedDrawn();
  E.MovingCurve = E.MovingPoint = -1;
  if (E.Moved && finished)
  {
    this->CurvesChanged();
  }
  return true;
}

bool vtkRAPInteractiveView::PrepareCurves()
{
  vtkRAPCurveEditor& E = this->Internals->Editor;
  return E.PrepareSurface(
    vtkPolyData::SafeDownCast(this->Internals->Illusion->GetInputDataObject(0, 0)));
}

void vtkRAPInteractiveView::RedrawCurves(bool all)
{
  vtkInternals* I = this->Internals;
  I->Editor.SyncCamera(I->Renderer->GetActiveCamera());
  I->Editor.Show(this->CurveMode, all);
  this->UpdateOverlay();
  if (I->Interactor && I->Interactor->GetRenderWindow())
  {
    I->Interactor->GetRenderWindow()->Render();
  }
}

void vtkRAPInteractiveView::CurvesChanged()
{
  vtkInternals* I = this->Internals;
  I->Editor.MakeCurves();
  I->Illusion->SetFieldSource(vtkRAPIllusion::FIELD_CURVES);
  I->Illusion->SetCurvesData(I->Editor.Curves);
  if (!this->UpdatePicture()) // the picture redraws the curves (all of them)
  {
    this->RedrawCurves(true);
  }
}

void vtkRAPInteractiveView::SetCurveMode(bool on)
{
  vtkInternals* I = this->Internals;
  vtkRAPCurveEditor& E = I->Editor;
  if (on == this->CurveMode)
  {
    return;
  }
  if (on && !this->PrepareCurves())
  {
    this->StatusText = "curve mode: the illusion has no surface yet";
    this->UpdateOverlay();
    return;
  }
  this->CurveMode = on;
  E.Hovered = -1;
  E.MovingCurve = E.MovingPoint = -1;
  vtkRAPIllusion* illusion = I->Illusion;
  const bool editing = illusion->GetFieldSource() == vtkRAPIllusion::FIELD_CURVES &&
                       illusion->GetInputDataObject(1, 0) == E.Curves.Get();
  if (on && !editing)
  {
    // The edits start from the curves of the picture on screen: its crest
    // lines (with their surface locations), or the user's curves.
    E.KeepCurves(illusion->GetSalientCurves());
    E.MakeCurves(); // the illusion's curves when the first edit comes
  }
  this->StatusText =
    on ? "curve mode: click a curve to remove it, click the surface to draw one" : "curve mode off";
  this->RedrawCurves(true);
  this->Modified();
}

vtkPolyData* vtkRAPInteractiveView::GetCurves()
{
  return this->Internals->Editor.Curves;
}

int vtkRAPInteractiveView::GetNumberOfDrawnPoints() const
{
  const vtkRAPCurveEditor& E = this->Internals->Editor;
  return E.Drawing ? static_cast<int>(E.Controls.back().size()) : 0;
}

vtkIdType vtkRAPInteractiveView::PickCurve(double x, double y)
{
  vtkRAPCurveEditor& E = this->Internals->Editor;
  if (!this->CurveMode || !this->PrepareCurves())
  {
    return -1;
  }
  E.SyncCamera(this->Internals->Renderer->GetActiveCamera());
  return E.PickLine(E.Curves, x, y, this->CurvePickDistance);
}

bool vtkRAPInteractiveView::RemoveCurve(vtkIdType cell)
{
  vtkRAPCurveEditor& E = this->Internals->Editor;
  const vtkIdType kept = static_cast<vtkIdType>(E.Kept.size());
  if (!this->CurveMode || cell < 0 || cell >= kept + static_cast<vtkIdType>(E.FinishedDrawn()))
  {
    return false;
  }
  if (cell < kept)
  {
    E.Kept.erase(E.Kept.begin() + cell);
  }
  else
  {
    E.Controls.erase(E.Controls.begin() + (cell - kept));
    E.Paths.erase(E.Paths.begin() + (cell - kept));
  }
  this->CurvesChanged();
  return true;
}

bool vtkRAPInteractiveView::AddCurvePoint(double x, double y)
{
  vtkRAPCurveEditor& E = this->Internals->Editor;
  if (!this->CurveMode || !this->PrepareCurves())
  {
    return false;
  }
  E.SyncCamera(this->Internals->Renderer->GetActiveCamera());
  vtkIdType vertex;
  if (!E.HitSurface(x, y, vertex))
  {
    return false;
  }
  if (!E.Drawing)
  {
    E.Controls.emplace_back();
    E.Paths.emplace_back();
    E.Drawing = true;
  }
  E.Controls.back().push_back(vertex);
  if (!E.MakePath(E.Controls.size() - 1))
  {
    // A curve stays on one piece of the surface (a chord through the air
    // between two would not be on it).
    E.Controls.back().pop_back();
    E.MakePath(E.Controls.size() - 1);
    this->StatusText = "drawing a curve: that point is on another piece of the surface than the "
                       "curve's; click on the same piece";
    this->RedrawCurves(false);
    return false;
  }
  this->StatusText = "drawing a curve: " + std::to_string(E.Controls.back().size()) +
                     " points ('f' finishes it, 'x' deletes a point)";
  this->RedrawCurves(false);
  return true;
}

bool vtkRAPInteractiveView::FinishCurve()
{
  vtkRAPCurveEditor& E = this->Internals->Editor;
  if (!this->CurveMode || !E.Drawing || E.Paths.back().size() < 2)
  {
    this->StatusText = "finish: no curve of two points or more is being drawn";
    this->RedrawCurves(false);
    return false;
  }
  E.Drawing = false;
  this->CurvesChanged();
  return true;
}

bool vtkRAPInteractiveView::DeleteCurvePoint()
{
  vtkInternals* I = this->Internals;
  vtkRAPCurveEditor& E = I->Editor;
  if (!this->CurveMode || E.Controls.empty())
  {
    return false;
  }
  int curve = -1, point = -1;
  if (I->Interactor)
  {
    const int* position = I->Interactor->GetEventPosition();
    E.SyncCamera(I->Renderer->GetActiveCamera());
    E.PickControl(position[0], position[1], curve, point);
  }
  if (curve < 0)
  {
    if (!E.Drawing)
    {
      this->StatusText = "delete point: no curve point under the mouse";
      this->RedrawCurves(false);
      return false;
    }
    curve = static_cast<int>(E.Controls.size()) - 1; // the last point of the one being drawn
    point = static_cast<int>(E.Controls.back().size()) - 1;
  }
  const bool finished = static_cast<size_t>(curve) < E.FinishedDrawn();
  std::vector<vtkIdType>& controls = E.Controls[curve];
  controls.erase(controls.begin() + point);
  E.MakePath(curve);
  if (controls.empty() || (finished && E.Paths[curve].size() < 2))
  {
    if (!finished)
    {
      E.Drawing = false;
    }
    E.Controls.erase(E.Controls.begin() + curve);
    E.Paths.erase(E.Paths.begin() + curve);
  }
  if (finished)
  {
    this->CurvesChanged();
  }
  else
  {
    this->RedrawCurves(false);
  }
  return true;
}

bool vtkRAPInteractiveView::SaveCurves(const char* fileName)
{
  vtkRAPCurveEditor& E = this->Internals->Editor;
  if (!this->CurveMode && E.Curves->GetNumberOfLines() == 0)
  {
    this->StatusText = "save curves: no edited curves (curve mode 'c' starts them)";
    return false;
  }
  if (!fileName || !*fileName)
  {
    this->StatusText = "save curves: no file name";
    return false;
  }
  const std::string folder = vtksys::SystemTools::GetFilenamePath(fileName);
  if (!folder.empty() && !vtksys::SystemTools::FileIsDirectory(folder))
  {
    this->StatusText = std::string("save curves: cannot write '") + fileName + "': the folder '" +
                       folder + "' does not exist";
    return false;
  }
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(E.Curves);
  writer->SetFileName(fileName);
  rap::MessageObserver messages;
  messages.Watch(writer);
  const int ok = writer->Write();
  if (!ok || messages.HasError() || writer->GetErrorCode() != 0)
  {
    this->StatusText = std::string("save curves: cannot write '") + fileName + "'" +
                       (messages.HasError() ? ": " + messages.GetFirstError() : "");
    return false;
  }
  this->StatusText =
    "wrote " + std::to_string(E.Curves->GetNumberOfLines()) + " curves to " + fileName;
  return true;
}

bool vtkRAPInteractiveView::LoadCurves(const char* fileName)
{
  vtkInternals* I = this->Internals;
  vtkRAPCurveEditor& E = I->Editor;
  vtkNew<vtkXMLPolyDataReader> reader;
  rap::MessageObserver messages;
  messages.Watch(reader);
  // (A file the reader cannot read makes VTK's pipeline print its own error.)
  const bool readable = fileName && *fileName && reader->CanReadFile(fileName);
  if (readable)
  {
    reader->SetFileName(fileName);
    reader->Update();
  }
  vtkPolyData* curves = reader->GetOutput();
  if (!readable || messages.HasError() || curves->GetNumberOfLines() == 0)
  {
    this->StatusText = std::string("load curves: cannot read polylines from '") +
                       (fileName ? fileName : "") + "'" +
                       (messages.HasError() ? ": " + messages.GetFirstError() : "");
    this->RedrawCurves(false);
    return false;
  }
  E.KeepCurves(curves);
  this->CurvesChanged();
  return true;
}

bool vtkRAPInteractiveView::RunIllusion()
{
  vtkInternals* I = this->Internals;
  vtkRAPIllusion* illusion = I->Illusion;
  const int* size = I->Renderer->GetSize();
  illusion->SetImageSize(std::max(size[0], 16), std::max(size[1], 16));
  // The illusion's errors reach the status line, not VTK's output window.
  rap::MessageObserver messages;
  messages.Watch(illusion);
  illusion->Update();
  if (*illusion->GetFailedStage())
  {
    this->StatusText =
      std::string(illusion->GetFailedStage()) + ": " + illusion->GetLastErrorText();
    return false;
  }
  return true;
}

bool vtkRAPInteractiveView::Initialize()
{
  vtkInternals* I = this->Internals;
  if (!I->Interactor || !I->Interactor->GetRenderWindow())
  {
    vtkErrorMacro(<< "Initialize needs an interactor with a render window (SetInteractor)");
    return false;
  }
  this->Initialized = true;
  const double start = vtkTimerLog::GetUniversalTime();
  vtkRAPIllusion* illusion = I->Illusion;
  I->Interactor->GetRenderWindow()->Render(); // the window's size is known from here
  illusion->SetUserCamera(nullptr);
  if (!this->RunIllusion())
  {
    this->ShowMapperView();
    this->UpdateOverlay();
    I->Interactor->Render();
    return false;
  }
  I->HomeCamera->DeepCopy(illusion->GetCamera());
  if (!this->ResetView())
  {
    return false;
  }
  char text[96];
  std::snprintf(text,
    sizeof text,
    "first picture (every stage) in %.2f s",
    vtkTimerLog::GetUniversalTime() - start);
  this->StatusText = text;
  this->UpdateOverlay();
  I->Interactor->Render();
  return true;
}

bool vtkRAPInteractiveView::ResetView()
{
  vtkInternals* I = this->Internals;
  vtkCamera* camera = I->Renderer->GetActiveCamera();
  camera->DeepCopy(I->HomeCamera);
  camera->Modified(); // vtkCamera::DeepCopy does not
  return this->UpdatePicture();
}

bool vtkRAPInteractiveView::UpdatePicture()
{
  vtkInternals* I = this->Internals;
  if (!this->Initialized)
  {
    return this->Initialize();
  }
  const double start = vtkTimerLog::GetUniversalTime();
  vtkRAPIllusion* illusion = I->Illusion;
  illusion->SetUserCamera(I->Renderer->GetActiveCamera());
  const bool ok = this->RunIllusion();
  if (ok)
  {
    I->Picture->DeepCopy(illusion->GetOutput());
    I->HavePicture = true;
    // The drag-time view starts from this stop's tiles and flow directions.
    illusion->ConfigureMapper(I->Mapper);
    I->Mapper->SetInputData(illusion->GetProcessedMesh());
    I->Renderer->TexturedBackgroundOn();
    I->Actor->VisibilityOff();
    this->ShowingPicture = true;
    std::string ran;
    for (int i = 0; i < illusion->GetNumberOfStages(); ++i)
    {
      if (illusion->GetStageExecuted(i) && std::string(illusion->GetStageName(i)) != "field")
      {
        ran += std::string(ran.empty() ? "" : ", ") + illusion->GetStageName(i);
      }
    }
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.2f s", vtkTimerLog::GetUniversalTime() - start);
    this->StatusText = "updated (" + ran + ") in " + seconds;
  }
  else
  {
    this->ShowMapperView();
  }
  if (this->CurveMode)
  {
    // The overlay for this camera (what the surface hides is not drawn).
    I->Editor.SyncCamera(I->Renderer->GetActiveCamera());
    I->Editor.Show(true, true);
  }
  this->UpdateOverlay();
  if (I->Interactor && I->Interactor->GetRenderWindow())
  {
    I->Interactor->GetRenderWindow()->Render();
  }
  this->LastUpdateSeconds = vtkTimerLog::GetUniversalTime() - start;
  return ok;
}

bool vtkRAPInteractiveView::HandleKey(char key)
{
  if (key == '+' || key == '=' || key == '-')
  {
    // The tolerance is for camera moves: a RAP size asked for re-tiles.
    vtkRAPIllusion* illusion = this->Internals->Illusion;
    const double tolerance = illusion->GetTileSizeTolerance();
    illusion->SetRAPSize(illusion->GetRAPSize() * (key == '-' ? 1.0 / 1.25 : 1.25));
    illusion->SetTileSizeTolerance(1.0);
    this->UpdatePicture();
    illusion->SetTileSizeTolerance(tolerance);
    return true;
  }
  for (const Binding& binding : Bindings())
  {
    if (binding.Act && binding.Keys[0] == key && binding.Keys[1] == '\0')
    {
      binding.Act(this);
      if (binding.After == Then::Redraw)
      {
        this->UpdateOverlay();
        if (this->Internals->Interactor)
        {
          this->Internals->Interactor->Render();
        }
      }
      else if (binding.After == Then::Update) // a setting changed: the picture for it
      {
        this->UpdatePicture();
      }
      return true;
    }
  }
  return false;
}

bool vtkRAPInteractiveView::SaveSnapshot(const char* fileName)
{
  if (!this->GetPicture() || !fileName || !*fileName)
  {
    this->StatusText = "write: no picture to write yet, or no file name";
    return false;
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(this->Internals->Picture);
  writer->SetFileName(fileName);
  rap::MessageObserver messages;
  messages.Watch(writer);
  writer->Write();
  if (messages.HasError() || writer->GetErrorCode() != 0)
  {
    this->StatusText = std::string("write: cannot write '") + fileName + "'" +
                       (messages.HasError() ? ": " + messages.GetFirstError() : "");
    return false;
  }
  this->StatusText = std::string("wrote ") + fileName;
  return true;
}

void vtkRAPInteractiveView::SetShowHelp(bool show)
{
  if (this->ShowHelp != show)
  {
    this->ShowHelp = show;
    this->UpdateOverlay();
    this->Modified();
  }
}

std::string vtkRAPInteractiveView::GetHelpText() const
{
  auto* self = const_cast<vtkRAPInteractiveView*>(this);
  std::string text;
  for (const Binding& binding : Bindings())
  {
    if (binding.CurveModeOnly && !this->CurveMode)
    {
      continue;
    }
    char line[128];
    const std::string value = binding.Value ? binding.Value(self) : std::string();
    std::snprintf(line, sizeof line, "%-4s %-17s %s\n", binding.Keys, binding.Name, value.c_str());
    text += line;
  }
  if (this->CurveMode)
  {
    return text + "click the green curve: remove it; click the surface\n"
                  "(shift-click anywhere on it): draw; drag a point: move it;\n"
                  "drag off the surface: orbit";
  }
  return text + "drag: orbit, shift-drag: pan, wheel: zoom";
}

void vtkRAPInteractiveView::UpdateOverlay()
{
  vtkInternals* I = this->Internals;
  I->Help->SetInput((this->GetHelpText() + "\n" + this->StatusText).c_str());
  I->Help->SetVisibility(this->ShowHelp);
}

void vtkRAPInteractiveView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SnapshotFileName: " << (this->SnapshotFileName ? this->SnapshotFileName : "")
     << "\n";
  os << indent << "CurvesFileName: " << (this->CurvesFileName ? this->CurvesFileName : "") << "\n";
  os << indent << "ShowHelp: " << this->ShowHelp << "\n";
  os << indent << "CurveMode: " << this->CurveMode << "\n";
  os << indent << "CurvePickDistance: " << this->CurvePickDistance << "\n";
  os << indent << "ShowingPicture: " << this->ShowingPicture << "\n";
  os << indent << "LastUpdateSeconds: " << this->LastUpdateSeconds << "\n";
  os << indent << "StatusText: " << this->StatusText << "\n";
}
