#include "rapParallelFor.h"

namespace rap
{

void SequentialFor(int count, const std::function<void(int, int)>& body)
{
  if (count > 0)
  {
    body(0, count);
  }
}

} // namespace rap
