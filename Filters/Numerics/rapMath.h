/**
 * @file    rapMath.h
 * @brief   The constants the VTK-free cores share (vtkMath::Pi() for them,
 *          without VTK): one home for pi.
 */
#ifndef rapMath_h
#define rapMath_h

namespace rap
{

constexpr double Pi = 3.14159265358979323846;
constexpr double TwoPi = 2.0 * Pi;

} // namespace rap

#endif
