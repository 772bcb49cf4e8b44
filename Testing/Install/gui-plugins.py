# Run by ParaView's GUI (paraview --script): writes the names of the plugins the GUI knows, as
# Tools > Manage Plugins lists them, to the file named by POINTDETAIL_GUI_PLUGINS.
import os

from paraview import servermanager

info = servermanager.vtkSMProxyManager.GetProxyManager().GetPluginManager().GetLocalInformation()
with open(os.environ["POINTDETAIL_GUI_PLUGINS"], "w") as out:
    out.write("\n".join(info.GetPluginName(i) for i in range(info.GetNumberOfPlugins())) + "\n")
