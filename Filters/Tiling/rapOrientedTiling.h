/**
 * @class   rap::OrientedTiling
 * @brief   VTK-free core of vtkRAPOrient: line or cross field in, oriented
 *          directions and per-face RAP tile coordinates out.
 *
 * Runs rap::Orientation (the tiles' sign choice) and, for field-aligned
 * tiling, rap::StripeParameterization on the oriented field (the stripe
 * energy leaves out the branch faces, whose field has no direction). Each face
 * takes the direction of the corner that agrees with most of the others (so
 * a cut runs between faces, not through them). Where the field jumps (turns
 * by more than 60 degrees along an edge, rap::DirectionContinues) a face
 * continues its reference corner's stripes over the corners across the jump,
 * except next to a singularity of the field. A face is singular where the
 * field has a non-zero index around it or the phase of u or v winds. Then
 * rap::FlowRegions turns each patterned face's motion (a multiple of 2 pi / N)
 * so that it is continuous inside regions and turned across the salient
 * curves, open ones included, and the face gets its corners' (u, v) on one
 * branch from the stripes for that motion: u runs along the motion. The
 * regions read only the orientation (the field's singular faces are their
 * holes), so they are found on a thread of their own while the stripes solve.
 * A face where only the stripes wind continues the stripes and motion of a
 * patterned neighbour that moves as it does (else of one where all its
 * neighbours move alike) across their shared edge, so that only true
 * singularities of the field stay without a pattern.
 */
#ifndef rapOrientedTiling_h
#define rapOrientedTiling_h

#include "rapFlowRegions.h"
#include "rapOrientation.h"
#include "rapParallelFor.h"
#include "rapStripeParameterization.h"
#include "vtkRAPFiltersModule.h" // for export macro

#include <array>
#include <string>
#include <vector>

namespace rap
{

class VTKRAPFILTERS_EXPORT OrientedTiling
{
public:
  struct Options
  {
    Orientation::Options Orient;
    /** The motion's choice (its Symmetry is Orient's). */
    FlowRegions::Options Flow;
    /** Compute the stripe coordinates (off for one tile per quad). */
    bool FieldAligned = true;
    StripeParameterization::Options Stripes;
  };

  /**
   * directions: a representative per vertex; curveEdges: the salient curves,
   * see rap::FlowRegions::Compute (or empty). The per-face loops and the
   * stripes' independent solves run through parallelFor (each face and each
   * solve independent, so the result does not depend on it;
   * vtkRAPOrient passes rap::SMPFor).
   */
  bool Compute(const SurfaceMesh& mesh, const std::vector<Vec3>& directions,
    const std::vector<signed char>& curveEdges, const Options& options, std::string& error,
    const ParallelFor& parallelFor = SequentialFor);

  /**
   * Free everything the last Compute built (the orientation, the motion
   * regions, the stripes and the per-face tables), as before a first
   * Compute, for a caller that has read what it needs (vtkRAPOrient once its
   * outputs are written: at 1M vertices these are several hundred MB that
   * the later stages would otherwise run beside).
   */
  void Release();

  const Orientation& GetOrientation() const { return this->Orient; }
  const FlowRegions& GetFlowRegions() const { return this->Flow; }
  const StripeParameterization& GetStripes() const { return this->Stripes; }

  /** Branch of corner k of face f for its motion: the tile's branch plus the face's turn. */
  int MotionBranch(int f, int k) const;
  /** Motion branch of vertex v: its corner's in its first non-singular fan face. */
  int VertexMotionBranch(int v) const { return this->VertexMotion[v]; }

  /** Index of the field around face f (units of 1/N), measured in the face's plane. */
  int FaceIndex(int f) const { return this->Indices[f]; }
  /** Corner whose direction face f follows. */
  int ReferenceCorner(int f) const { return this->References[f]; }
  /** Motion direction of face f at its reference corner (unit, 3D). */
  Vec3 FaceDirection(const SurfaceMesh& mesh, int f) const;
  /** Per-corner (u, v) of face f (field-aligned tiling only). */
  const std::array<Eigen::Vector2d, 3>& FaceCoordinates(int f) const { return this->UV[f]; }
  /**
   * No pattern on face f: a singularity of the field (or, for one tile per
   * quad, of the stripes). Field-aligned faces where only the stripes wind
   * continue a patterned neighbour's stripes instead (PatternFace).
   */
  bool IsSingular(int f) const { return this->Singular[f] != 0; }
  /** The face whose stripes and motion face f shows: f itself, or the neighbour it continues. */
  int PatternFace(int f) const { return this->Source.empty() ? f : this->Source[f]; }
  int NumberOfSingularFaces() const;

  ///@{
  /**
   * Wall-clock seconds of the last Compute's stages. FlowSeconds overlaps
   * StripeSeconds and CoordinateSeconds' first part: the motion's regions
   * are found beside the stripes.
   */
  double OrientSeconds = 0.0;
  double StripeSeconds = 0.0;
  double FlowSeconds = 0.0;
  double CoordinateSeconds = 0.0;
  ///@}

private:
  void ClassifyFaces(const SurfaceMesh& mesh, const std::vector<Vec3>& representative,
    const ParallelFor& parallelFor);
  void MarkNearSingular(const SurfaceMesh& mesh);
  void ComputeVertexMotion(const SurfaceMesh& mesh);
  bool ComputeStripes(const SurfaceMesh& mesh,
    const Options& options,
    std::string& error,
    const ParallelFor& parallelFor);
  void ComputeCoordinates(const SurfaceMesh& mesh, const ParallelFor& parallelFor, bool motion);
  int WindingSource(const SurfaceMesh& mesh, int f, int& edge) const;
  void FillStripeWindings(const SurfaceMesh& mesh);

  Orientation Orient;
  FlowRegions Flow;
  StripeParameterization Stripes;
  BigVector<int> VertexMotion;
  // Per face: huge-page memory, whose first touch is cheap.
  BigVector<int> Indices;
  BigVector<int> References;
  BigVector<char> Singular;
  std::vector<char> NearSingular; // shares a vertex with a singularity of the field
  BigVector<std::array<Eigen::Vector2d, 3>> UV;
  std::vector<int> Source;
};

} // namespace rap

#endif
