/**
 * @file    rapArrayRanges.h
 * @brief   Reading and writing the stages' arrays without a virtual call per
 *          value (header only, not installed).
 *
 * rap::DispatchArray calls body with the array as its concrete type when it
 * is one of the types the stages write (float, double, int, vtkIdType,
 * signed and unsigned char, in VTK's ordinary array-of-structures layout),
 * so that vtk::DataArrayTupleRange and vtk::DataArrayValueRange on it inline
 * to plain loads; any other array (another value type, a structure-of-arrays
 * or implicit array) goes to body as vtkDataArray*, whose ranges use the
 * generic API: slower, the same values. Values convert as GetComponent
 * would (to double, exactly for these types), so results do not depend on
 * which path ran.
 *
 *   rap::DispatchArray(array, [&](auto* typed) {
 *     const auto tuples = vtk::DataArrayTupleRange<3>(typed);
 *     ...
 *   });
 */
#ifndef rapArrayRanges_h
#define rapArrayRanges_h

#include "vtkAOSDataArrayTemplate.h"
#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkPoints.h"
#include "vtkTypeList.h"

#include <utility>
#include <vector>

namespace rap {

/** The array types the stages write: read through their own type. */
using StageArrays = vtkTypeList::Create<vtkAOSDataArrayTemplate<double>,
  vtkAOSDataArrayTemplate<float>,
  vtkAOSDataArrayTemplate<int>,
  vtkAOSDataArrayTemplate<vtkIdType>,
  vtkAOSDataArrayTemplate<signed char>,
  vtkAOSDataArrayTemplate<unsigned char>>;

/** body(typed array) for the stage array types, body(array) for any other. */
template<typename Body>
void DispatchArray(vtkDataArray* array, Body&& body)
{
  if (!vtkArrayDispatch::DispatchByArray<StageArrays>::Execute(array, body))
  {
    body(array);
  }
}

/**
 * The points' coordinates as 3-vectors (any type brace-built from three doubles,
 * e.g. rap::Vec3), read once through the points' own array type: for loops
 * that would call vtkPoints::GetPoint (a virtual GetTuple) per point.
 */
template<typename Vector>
void ReadPoints(vtkPoints* points, std::vector<Vector>& out)
{
  out.clear();
  if (!points)
  {
    return;
  }
  out.resize(static_cast<size_t>(points->GetNumberOfPoints()));
  DispatchArray(points->GetData(), [&out](auto* typed) {
    size_t i = 0;
    for (const auto p : vtk::DataArrayTupleRange<3>(typed))
    {
      out[i++] = Vector{ static_cast<double>(p[0]), static_cast<double>(p[1]),
        static_cast<double>(p[2]) };
    }
  });
}

} // namespace rap

#endif
