/**
 * @file    rapTileFrame.h
 * @brief   The frame of one tiled cell: how its RAP coordinates map to space,
 *          and which direction slice a world direction falls in there. One
 *          rule for vtkRAPOrient (which writes RAPSlice) and vtkRAPMapper
 *          (which fits slices itself when RAPSlice is absent), so that the
 *          two always agree.
 */
#ifndef rapTileFrame_h
#define rapTileFrame_h

#include "vtkRAPFiltersModule.h" // for export macro

#include <Eigen/Core>

#include <cstddef>

namespace rap
{

/** Maps RAP coordinate directions (s, t) to space: the columns are dP/ds and dP/dt. */
using TileFrame = Eigen::Matrix<double, 3, 2>;

/**
 * The least-squares affine fit P ~ Pc + J (Q - Qc) of a cell's n corners p
 * (space) and q (RAP coordinates), Pc and Qc their centroids. False (frame
 * zero) when the coordinates are degenerate: all on one line, or equal.
 */
VTKRAPFILTERS_EXPORT bool FitTileFrame(
  const Eigen::Vector3d* p, const Eigen::Vector2d* q, std::size_t n, TileFrame& frame);

/**
 * The slice, 0 to slices - 1, of world direction w in the frame: the angle
 * of w's coordinate direction (J^T J)^-1 J^T w from +s, counter-clockwise
 * towards +t, rounded to the nearest of slices equal steps. -1 when it is
 * undefined (w zero or not finite, or a degenerate frame).
 */
VTKRAPFILTERS_EXPORT int SliceOfDirection(
  const TileFrame& frame, const Eigen::Vector3d& w, int slices);

} // namespace rap

#endif
