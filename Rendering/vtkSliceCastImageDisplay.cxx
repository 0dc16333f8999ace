#include "vtkSliceCastImageDisplay.h"

#include "vtkObjectFactory.h"

vtkSliceCastImageDisplay* vtkSliceCastImageDisplay::New()
{
  // As vtkAbstractObjectFactoryNewMacro, without its warning: no override is an expected
  // state (the mapper then draws through vtkRayCastImageDisplayHelper), met on every frame.
  return static_cast<vtkSliceCastImageDisplay*>(
    vtkObjectFactory::CreateInstance("vtkSliceCastImageDisplay", true));
}

void vtkSliceCastImageDisplay::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
