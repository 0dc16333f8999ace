vtk_module_add_module(VTK::RemotingSliceCast
  CLASSES vtkSliceCastVolumeRepresentation)
# The mapper's display comes from VTK's object factory: the representation, which makes the
# mapper, initialises the OpenGL display's module when the plugin loads.
vtk_module_autoinit(TARGETS RemotingSliceCast MODULES VTK::RenderingSliceCastOpenGL2)
paraview_add_server_manager_xmls(XMLS SliceCastRepresentation.xml)
