#include "rapTestChain.h"

namespace rap
{
namespace test
{

FlowerCrestLines::FlowerCrestLines()
{
  this->Flower->SetThetaResolution(24);
  this->Flower->SetPhiResolution(48);
  this->Flower->OutputTrianglesOn();
  this->Crests->SetInputConnection(this->Flower->GetOutputPort());
}

} // namespace test
} // namespace rap
