# Server-manager (client-side) classes the plugin's XML names: ParaView creates a proxy or domain
# of XML tag <X> as class vtkSMX through the client-server interpreter, so they live in a module
# that paraview_add_plugin wraps for it (Filters stays free of ParaView).
vtk_module_add_module(DIG::ServerManager
  CLASSES vtkSMDIGInputDomain vtkSMDIGSourceProxy)
