// The default chain's first stages as the tests of the later ones build
// them: the built-in flower and its crest lines.
#ifndef rapTestChain_h
#define rapTestChain_h

#include "vtkCrestLines.h"
#include "vtkNew.h"
#include "vtkRAPFlowerSource.h"

namespace rap
{
namespace test
{

/**
 * A small triangulated flower (ThetaResolution 24, PhiResolution 48,
 * OutputTriangles on) and vtkCrestLines on it with its defaults, connected
 * and not yet updated.
 */
struct FlowerCrestLines
{
  FlowerCrestLines();

  vtkNew<vtkRAPFlowerSource> Flower;
  vtkNew<vtkCrestLines> Crests;
};

} // namespace test
} // namespace rap

#endif
