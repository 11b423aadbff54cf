/**
 * @file    rapParallelFor.h
 * @brief   The parallel loop that VTK-free cores (namespace rap) take from
 *          their VTK classes.
 *
 * A core runs its independent loops through a ParallelFor argument, so that
 * the VTK class can pass rap::SMPFor (rapPolyData.h, vtkSMPTools) while the
 * core stays free of VTK. Bodies must give the same result for any split of
 * the range.
 */
#ifndef rapParallelFor_h
#define rapParallelFor_h

#include "vtkRAPFiltersModule.h" // for export macro

#include <functional>

namespace rap
{

/** Runs body(begin, end) over sub-ranges that together cover [0, count). */
using ParallelFor = std::function<void(int count, const std::function<void(int, int)>& body)>;

/** The sequential ParallelFor: body(0, count). */
VTKRAPFILTERS_EXPORT void SequentialFor(int count, const std::function<void(int, int)>& body);

} // namespace rap

#endif
