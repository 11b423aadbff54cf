/**
 * @class   rap::OrientedTiling
 * @brief   VTK-free core of vtkRAPOrient: line or cross field in, oriented
 *          directions and per-face RAP tile coordinates out.
 *
 * Runs rap::Orientation (sign choice, regions, cuts) and, for field-aligned
 * tiling, rap::StripeParameterization on the oriented field (the stripe
 * energy leaves out the branch faces, whose field has no direction). Each face
 * then takes the motion direction of the corner that agrees with most of the
 * others (so a cut runs between faces, not through them) and gets its corners'
 * (u, v) on one branch from the stripes. A face is singular where the field has
 * a non-zero index around it or the phase of u or v winds.
 */
#ifndef rapOrientedTiling_h
#define rapOrientedTiling_h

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
    /** Compute the stripe coordinates (off for one tile per quad). */
    bool FieldAligned = true;
    StripeParameterization::Options Stripes;
  };

  /**
   * directions: a representative per vertex; curveEdges: see rap::Orientation.
   * The per-face loops run through parallelFor (each face independent, so the
   * result does not depend on it; vtkRAPOrient passes rap::SMPFor).
   */
  bool Compute(const SurfaceMesh& mesh, const std::vector<Vec3>& directions,
    const std::vector<char>& curveEdges, const Options& options, std::string& error,
    const ParallelFor& parallelFor = SequentialFor);

  const Orientation& GetOrientation() const { return this->Orient; }
  const StripeParameterization& GetStripes() const { return this->Stripes; }

  /** Index of the field around face f (units of 1/N), measured in the face's plane. */
  int FaceIndex(int f) const { return this->Indices[f]; }
  /** Corner whose direction face f follows. */
  int ReferenceCorner(int f) const { return this->References[f]; }
  /** Oriented motion direction of face f at its reference corner (unit, 3D). */
  Vec3 FaceDirection(const SurfaceMesh& mesh, int f) const;
  /** Per-corner (u, v) of face f (field-aligned tiling only). */
  const std::array<Eigen::Vector2d, 3>& FaceCoordinates(int f) const { return this->UV[f]; }
  /** No pattern on face f: a singularity of the field or of the stripes. */
  bool IsSingular(int f) const { return this->Singular[f] != 0; }
  int NumberOfSingularFaces() const;

  ///@{
  /** Wall-clock seconds of the last Compute's stages. */
  double OrientSeconds = 0.0;
  double StripeSeconds = 0.0;
  double CoordinateSeconds = 0.0;
  ///@}

private:
  Orientation Orient;
  StripeParameterization Stripes;
  // Per face: huge-page memory, whose first touch is cheap.
  BigVector<int> Indices;
  BigVector<int> References;
  BigVector<char> Singular;
  BigVector<std::array<Eigen::Vector2d, 3>> UV;
};

} // namespace rap

#endif
