// The plugin's default colour maps (ShellMapsSettings.json): the Checkerboard array in two colours
// (grey below range: points outside the shell) and Tet Stretch's NormalizedL2Stretch on the fixed
// range 1 to 1.5 (as python/figures.py), not rescaled to the data (a few slivers would wash the
// map out), the checkerboard's two values annotated (even cube, odd cube); and the plugin's OBJ
// reader as the default reader of *.obj (File > Open asks no more which reader; ParaView's
// Settings > Miscellaneous > Default reader details). They are added to ParaView's settings when
// the plugin library is loaded, below the user's and the site's settings, so a colour map saved as
// the default for these arrays (Color Map Editor) or the user's own default readers still win.
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMProxyManager.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSettings.h"

#include "ShellMapsSettingsJson.h"  // shellmaps_settings_json, generated from ShellMapsSettings.json

namespace {

struct ShellMapsDefaultSettings {
  ShellMapsDefaultSettings() {
    // Below the user settings (priority VTK_DOUBLE_MAX) and ParaView-SiteSettings.json (1.0).
    vtkSMSettings::GetInstance()->AddCollectionFromString(shellmaps_settings_json, 0.01);
    // Loaded into a running session (Manage Plugins, pvpython's LoadPlugin), the session's settings
    // proxy was made before: give it the default reader when the user has set none.
    if (!vtkSMProxyManager::IsInitialized()) return;
    vtkSMSessionProxyManager* pxm = vtkSMProxyManager::GetProxyManager()->GetActiveSessionProxyManager();
    vtkSMProxy* readers = pxm ? pxm->GetProxy("settings", "RepresentedArrayListSettings") : nullptr;
    if (!readers || !readers->GetProperty("ReaderDetails") ||
        vtkSMPropertyHelper(readers, "ReaderDetails").GetNumberOfElements() != 0)
      return;
    vtkSMSettings::GetInstance()->GetProxySettings(readers);  // the settings, ours added
    readers->UpdateVTKObjects();
  }
};

const ShellMapsDefaultSettings install_defaults;

}  // namespace
