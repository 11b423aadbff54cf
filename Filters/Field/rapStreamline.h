/**
 * @file    rapStreamline.h
 * @brief   VTK-free streamlines of a line or cross field on a triangle mesh,
 *          traced face to face, and the mesh edges that follow them.
 *
 * The field is one unit tangent representative per vertex (the N directions
 * are it turned by multiples of 2 pi / N). Inside a face the direction is the
 * barycentric mean of its corners' directions, each first turned to the
 * branch nearest the current heading (so a line field needs no signs), taken
 * at the midpoint of each step (second order); the line runs straight to the
 * edge it leaves the face by, and carries its heading over the hinge into the
 * next face (as vtkStreamTracer's surface mode does). The trace stops where
 * Stop says so for the face it would enter (or the edge it crosses), at the
 * mesh boundary, where the field vanishes or turns back, where it comes back
 * into a face it ran through (it circles a vertex or closes on itself; End
 * Singular), after MaximumLength, or after MaximumFaces faces.
 *
 * Vertices: each crossing of an edge also snaps to the nearer of the edge's
 * two ends; two consecutive such vertices are corners of the face in between,
 * so they are equal or joined by one of its edges, and the vertex path runs
 * along mesh edges. Short back-and-forth loops of that path are removed.
 */
#ifndef rapStreamline_h
#define rapStreamline_h

#include "rapSurfaceMesh.h"
#include "vtkRAPFiltersModule.h" // for export macro

#include <functional>
#include <vector>

namespace rap
{

struct VTKRAPFILTERS_EXPORT StreamlineOptions
{
  /** 1 vector, 2 line, 4 cross field. */
  int Symmetry = 2;
  double MaximumLength = 1.0;
  int MaximumFaces = 1000000;
};

struct VTKRAPFILTERS_EXPORT Streamline
{
  enum class End
  {
    Stopped,  ///< Stop said so
    Boundary, ///< left the mesh
    Singular, ///< the field vanished or turned back, or the line came back into a face
    Length    ///< MaximumLength or MaximumFaces reached
  };
  /** The traced line: its start, then every edge crossing. */
  std::vector<Vec3> Points;
  /** Faces it ran through, in order. */
  std::vector<int> Faces;
  /** Mesh vertices along it (start vertex first), joined by mesh edges. */
  std::vector<int> Vertices;
  End Reason = End::Length;
  double Length = 0.0;
};

/**
 * Trace from vertex `start` along `heading` (a tangent vector there; the
 * field's branch nearest to it is followed). stop(h) is asked before crossing
 * half-edge h (from the current face into its twin's); returning true ends
 * the trace at h's nearer end.
 */
VTKRAPFILTERS_EXPORT Streamline TraceStreamline(const SurfaceMesh& mesh,
  const std::vector<Vec3>& field, int start, const Vec3& heading,
  const std::function<bool(int)>& stop, const StreamlineOptions& options);

} // namespace rap

#endif
