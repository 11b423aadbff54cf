// Links the installed modules and runs one filter of each.
#include "vtkPolyData.h"
#include "vtkRAPFlowerSource.h"
#include "vtkRAPPatternSource.h"
#include "vtkImageData.h"
#include "vtkNew.h"

#include <iostream>

int main()
{
  vtkNew<vtkRAPFlowerSource> flower;
  flower->Update();
  vtkNew<vtkRAPPatternSource> patterns;
  patterns->SetResolution(8);
  patterns->Update();
  int dims[3];
  patterns->GetOutput()->GetDimensions(dims);
  std::cout << flower->GetOutput()->GetNumberOfPoints() << " points, " << dims[2] << " slices\n";
  return flower->GetOutput()->GetNumberOfPoints() > 0 && dims[2] == 36 ? 0 : 1;
}
