// The plugin's default colour maps (ShellMapsSettings.json): the Checkerboard array in two colours
// (grey below range: points outside the shell) and Tet Stretch's NormalizedL2Stretch on the fixed
// range 1 to 1.5 (as python/figures.py), not rescaled to the data (a few slivers would wash the
// map out). They are added to ParaView's settings when the plugin library is loaded, below the
// user's and the site's settings, so a colour map saved as the default for these arrays (Color Map
// Editor) still wins.
#include "vtkSMSettings.h"

#include "ShellMapsSettingsJson.h"  // shellmaps_settings_json, generated from ShellMapsSettings.json

namespace {

struct ShellMapsDefaultSettings {
  ShellMapsDefaultSettings() {
    // Below the user settings (priority VTK_DOUBLE_MAX) and ParaView-SiteSettings.json (1.0).
    vtkSMSettings::GetInstance()->AddCollectionFromString(shellmaps_settings_json, 0.01);
  }
};

const ShellMapsDefaultSettings install_defaults;

}  // namespace
