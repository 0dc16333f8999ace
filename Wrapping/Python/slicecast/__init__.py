"""SliceCast for Python: vtkSliceCastVolumeMapper, a CPU volume mapper that takes the
place of vtkFixedPointVolumeRayCastMapper in a VTK pipeline (same input, same
vtkVolumeProperty, same camera, matching images).

    from slicecast import vtkSliceCastVolumeMapper

    mapper = vtkSliceCastVolumeMapper()  # was vtkFixedPointVolumeRayCastMapper()
    mapper.SetInputConnection(reader.GetOutputPort())
    volume.SetMapper(mapper)

Works with Debian's python3-vtk9, in any vtkRenderer built from `import vtk` or
`vtkmodules`.
"""

# The mapper's base classes (vtkVolumeMapper and its parents) live in VTK's own modules;
# importing them first lets the wrapped class find its bases.
import vtkmodules.vtkRenderingVolume  # noqa: F401

from .vtkRenderingSliceCast import vtkSliceCastVolumeMapper

# The mapper's OpenGL display (a texture of the image's size, drawn texel on pixel): importing
# its module registers it with VTK's object factory. Without it the mapper draws through
# VTK's display helper (vtkmodules.vtkRenderingVolumeOpenGL2), as the fixed-point mapper does.
from . import vtkRenderingSliceCastOpenGL2  # noqa: F401

__all__ = ["vtkSliceCastVolumeMapper"]
