/**
 * @file    rapPolyData.h
 * @brief   Conversions between vtkPolyData and the VTK-free rap::SurfaceMesh.
 *
 * The only place where vtkRAP filters turn VTK cells into triangles: polygons
 * (triangles, quads, larger polygons) are fan-triangulated, triangle strips
 * are split, vertices and lines are ignored. Each mesh face remembers the
 * input cell it came from so that cell arrays can be mapped back.
 *
 * With Repair::Full the soup is also repaired (rap::RepairTriangles: seams
 * welded, duplicate faces dropped, non-manifold edges and points split into
 * sheets, orientation made consistent) whenever it needs it: a mesh that
 * builds cleanly and has no coincident boundary points is used as it is (the
 * checks cost about 4 ms per million vertices). Mesh vertices are then no longer input points one for one:
 * VertexOfPoint and PointOfVertex map between them (welded points share a
 * vertex; a point split into sheets maps to its first sheet, and each extra
 * sheet's vertex back to it), so that point outputs keep one tuple per input
 * point and cell outputs one per input cell.
 */
#ifndef rapPolyData_h
#define rapPolyData_h

#include "rapCurveSnap.h"
#include "rapHugePages.h"
#include "rapMeshRepair.h"
#include "rapParallelFor.h"
#include "rapSurfaceMesh.h"
#include "vtkAbstractArray.h"    // for VTK_DATA_ARRAY_FREE
#include "vtkPoints.h"           // for InputPointData
#include "vtkRAPFiltersModule.h" // for export macro
#include "vtkSmartPointer.h"     // for NewHugeArray
#include "vtkType.h"             // for vtkIdType

#include <array>
#include <memory>
#include <string>
#include <vector>

class vtkDataArray;
class vtkDataSet;
class vtkPolyData;

namespace rap
{

struct VTKRAPFILTERS_EXPORT PolyDataMesh
{
  /**
   * Repair::Full repairs the mesh when it needs it (see the file comment);
   * what every stage uses. Repair::None builds the triangles as they are
   * (non-manifold input is an error) and keeps mesh vertex v = input point v:
   * only for callers that still index point arrays by mesh vertex.
   */
  enum class Repair
  {
    None,
    Full
  };

  SurfaceMesh Mesh;
  /** Input cell id of each mesh face. */
  std::vector<vtkIdType> FaceCell;
  /** Number of polygon cells (not lines or vertices) in the input. */
  vtkIdType NumberOfPolygonCells = 0;
  /** What the repair changed (empty when the mesh needed none). */
  RepairReport Repairs;

  /**
   * Build from the input's points and polygon cells. Returns false with a
   * one-line error (empty input, no polygons, a cell that refers to a point
   * that does not exist, NaN points, non-manifold without repair, ...);
   * points no polygon uses may hold anything (NaN included): they are ignored. level is passed on to SurfaceMesh::Build (filters
   * that need no vertex frames ask for the lighter Topology build).
   */
  bool Build(vtkPolyData* input, std::string& error,
    SurfaceMesh::BuildLevel level = SurfaceMesh::BuildLevel::Full, Repair repair = Repair::None);

  /**
   * The start of the filters that read a surface's topology only
   * (vtkCrestLines, vtkPrincipalCurvatures): every one of the output arrays'
   * names set, then Build at the Topology level with the full repair. False
   * with the whole message otherwise ("every output array needs a name", or
   * "cannot " + task + ": " and Build's error).
   */
  bool BuildTopologyFor(vtkPolyData* input,
    const std::vector<const char*>& outputNames,
    const char* task,
    std::string& error);

  /** One line for a warning: what was repaired, dropped or reoriented ("" if nothing). */
  std::string Warnings() const;

  ///@{
  /**
   * Input points <-> mesh vertices. VertexOfPoint is -1 for a point that no
   * kept face uses; PointOfVertex is defined for every vertex.
   * KeepsPointIds() is true when both are the identity (no weld or split).
   */
  vtkIdType NumberOfInputPoints() const { return this->InputPoints; }
  int VertexOfPoint(vtkIdType point) const
  {
    const int v = this->PointVertex.empty() ? static_cast<int>(point) : this->PointVertex[point];
    return this->Mesh.IsUsedVertex(v) ? v : -1;
  }
  vtkIdType PointOfVertex(int vertex) const
  {
    return this->VertexPoint.empty() ? vertex : this->VertexPoint[vertex];
  }
  bool KeepsPointIds() const { return this->VertexPoint.empty(); }
  /** Per-point values (one per input point) as per-vertex ones. */
  template <class T>
  std::vector<T> ToVertices(std::vector<T> perPoint) const
  {
    if (this->KeepsPointIds())
    {
      perPoint.resize(this->Mesh.NumberOfVertices());
      return perPoint;
    }
    std::vector<T> perVertex(this->Mesh.NumberOfVertices());
    for (int v = 0; v < this->Mesh.NumberOfVertices(); ++v)
    {
      perVertex[v] = perPoint[this->PointOfVertex(v)];
    }
    return perVertex;
  }
  ///@}

  /**
   * Per mesh edge: 1 where both of its faces come from one quad cell (the
   * diagonal that triangulating the quad made), else 0. Edges between two
   * triangles of one strip or polygon fan are real edges of the surface.
   */
  std::vector<char> QuadDiagonals() const;

  /** The mesh's triangles on the mesh's points (cell id = face id), e.g. for a locator. */
  vtkSmartPointer<vtkPolyData> NewTrianglePolyData() const;

  struct Soup; // the triangles as read, before any repair (rapPolyData.cxx)

private:
  bool ReadSoup(vtkPolyData* input, Soup& soup, std::string& error);
  bool NeedsRepair() const;
  bool BuildRepaired(vtkPolyData* input, SurfaceMesh::BuildLevel level, std::string& error);
  void SetFaceCells(const Soup& soup, const std::vector<int>* origin);

  vtkIdType InputPoints = 0;
  vtkSmartPointer<vtkPoints> InputPointData; // reused when vertices are the points
  std::vector<int> PointVertex;              // per input point; empty: the identity
  std::vector<vtkIdType> VertexPoint;        // per mesh vertex; empty: the identity
  std::vector<char> QuadFace;                // per mesh face: from a four-point polygon
};

/**
 * Input checks shared by the filters and the program, so that a damaged
 * vtkPolyData gets one clear line instead of a read out of bounds.
 *
 * CheckPointIds: every cell (vertices, lines, polygons, strips) refers only
 * to points that exist. CheckArrayLength: array has exactly one tuple per
 * point (association vtkDataObject::POINT) or per cell (vtkDataObject::CELL)
 * of mesh. Both return false with a one-line error naming the first fault.
 */
VTKRAPFILTERS_EXPORT bool CheckPointIds(vtkPolyData* mesh, std::string& error);
VTKRAPFILTERS_EXPORT bool CheckArrayLength(vtkDataArray* array,
  vtkDataSet* mesh,
  int association,
  std::string& error);

/**
 * Which points the surface cells (polygons and strips) use: 1 per used point.
 * The point ids must be valid (CheckPointIds).
 */
VTKRAPFILTERS_EXPORT std::vector<char> SurfacePoints(vtkPolyData* mesh);

/**
 * The first point that a surface cell uses and whose coordinates are NaN or
 * infinite, or -1 when there is none. Points no cell uses do not matter: a
 * file may carry them, and every filter ignores them. The point ids must be
 * valid (CheckPointIds).
 */
VTKRAPFILTERS_EXPORT vtkIdType FirstNonFiniteSurfacePoint(vtkPolyData* mesh);

/**
 * Read a point array as 3-vectors (3 components) or symmetric 3x3 tensors
 * (6 components in VTK's order XX, YY, ZZ, XY, YZ, XZ, or 9 row-major).
 * Returns false with an error when the number of components is wrong or a
 * value is NaN; values then holds nothing.
 */
VTKRAPFILTERS_EXPORT bool ReadVectors(
  vtkDataArray* array, std::vector<Vec3>& values, std::string& error);
VTKRAPFILTERS_EXPORT bool ReadSymmetricTensors(
  vtkDataArray* array, std::vector<Eigen::Matrix3d>& values, std::string& error);

/**
 * The mesh locations that curve points carry, as vtkCrestLines writes them:
 * point array edgeArray (2 components: the input points of the edge a curve
 * point lies on, the same id twice for a point on a vertex) and weightArray
 * (1 component, w: the point is (1 - w) p0 + w p1), as locations on mesh's
 * vertices. Empty when the curves lack either array or it has another shape.
 * Per curve point, the location is unknown (A = -1) where it does not hold
 * on this mesh: an id that is no used input point, or a located point more
 * than 1e-4 mean edge lengths from the curve point (curves made on another
 * mesh, or moved); whether two locations share a face the caller asks
 * CurveSnap::SegmentFace.
 */
VTKRAPFILTERS_EXPORT std::vector<MeshLocation> ReadCurveLocations(vtkPolyData* curves,
  const PolyDataMesh& mesh, const char* edgeArray, const char* weightArray);

/** A ParallelFor (rapParallelFor.h) on vtkSMPTools, for the VTK classes to hand their cores. */
VTKRAPFILTERS_EXPORT void SMPFor(int count, const std::function<void(int, int)>& body);

/**
 * A new output array of tuples x components values in huge-page memory
 * (AllocateHuge), owned by the array and not initialised: for outputs that a
 * filter writes completely, whose first touch is then cheap on big meshes.
 * ArrayType is a vtkAOSDataArrayTemplate such as vtkDoubleArray.
 */
template <class ArrayType>
vtkSmartPointer<ArrayType> NewHugeArray(const char* name, int components, vtkIdType tuples)
{
  using Value = typename ArrayType::ValueType;
  auto array = vtkSmartPointer<ArrayType>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  const vtkIdType values = components * tuples;
  array->SetArray(static_cast<Value*>(AllocateHuge(sizeof(Value) * values)), values, 0,
    vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  return array;
}

/**
 * What a kept mesh was built from (ReuseMesh of vtkTensorFieldPropagate and
 * vtkRAPOrient): the input's points and cell arrays as objects with their
 * modification times, and its numbers of points and cells. Compared, never
 * dereferenced: equal keys mean the same geometry and topology, whatever
 * happened to the input's data arrays, and also for a new vtkPolyData that
 * shares them (an upstream filter's new output).
 */
class VTKRAPFILTERS_EXPORT SurfaceKey
{
public:
  SurfaceKey() = default;
  explicit SurfaceKey(vtkPolyData* input);
  bool operator==(const SurfaceKey& other) const;
  bool operator!=(const SurfaceKey& other) const { return !(*this == other); }

private:
  struct Part
  {
    const void* Object = nullptr;
    vtkMTimeType Time = 0;
  };
  std::array<Part, 5> Parts{}; // points, verts, lines, polys, strips
  vtkIdType Points = 0, Cells = 0;
};

/**
 * The end of the update of a filter that keeps its mesh structures between
 * updates (ReuseMesh, ReleaseCache(): vtkTensorFieldPropagate, vtkRAPOrient):
 * unless the update reached Keep() and the filter keeps them, they are
 * released when the guard goes (a failed update keeps nothing).
 */
template <class Filter>
class KeptMeshGuard
{
public:
  explicit KeptMeshGuard(Filter* filter)
    : Self(filter)
  {
  }
  ~KeptMeshGuard()
  {
    if (!this->Kept || !this->Self->GetReuseMesh())
    {
      this->Self->ReleaseCache();
    }
  }
  KeptMeshGuard(const KeptMeshGuard&) = delete;
  KeptMeshGuard& operator=(const KeptMeshGuard&) = delete;
  /** The update succeeded: what it built may be kept. */
  void Keep() { this->Kept = true; }

private:
  Filter* Self;
  bool Kept = false;
};

/**
 * The mesh structures a filter keeps between updates (ReuseMesh:
 * vtkTensorFieldPropagate, vtkRAPOrient), built or found again. Core has
 * members Surface (PolyDataMesh), Snap (std::unique_ptr<CurveSnap>) and Key
 * (SurfaceKey). With reuse on and cache built from input's points and cells
 * as they are now, returns cache (reused true); else builds a new Core in
 * cache: the fully repaired mesh, its curve snapper, then finish(core) for
 * what the filter adds. nullptr with error when the surface cannot be built.
 */
template<class Core, class Finish>
Core* KeptSurface(std::unique_ptr<Core>& cache,
  bool reuse,
  vtkPolyData* input,
  bool& reused,
  std::string& error,
  Finish&& finish)
{
  if (reuse && cache && cache->Key == SurfaceKey(input))
  {
    reused = true;
    return cache.get();
  }
  cache.reset();
  auto core = std::make_unique<Core>();
  if (!core->Surface.Build(input, error, SurfaceMesh::BuildLevel::Full, PolyDataMesh::Repair::Full))
  {
    return nullptr;
  }
  core->Snap = std::make_unique<CurveSnap>(core->Surface.Mesh);
  finish(*core);
  core->Key = SurfaceKey(input); // as the next update will see it
  cache = std::move(core);
  return cache.get();
}

} // namespace rap

#endif
