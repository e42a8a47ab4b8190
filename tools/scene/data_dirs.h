#pragma once
// Where the program and libbrownout find their data (shaders/, assets/):
// beside their installed selves under PREFIX/share/brownout, so an
// installed copy works wherever `cmake --install --prefix` put it, or else
// the source tree they were built from, so the build tree needs no install.

#include <filesystem>

namespace brownout::tools {

// PREFIX/share/brownout when the code runs from an installed program or
// library (found from the file it was loaded from, not the working
// directory or $PATH) and that folder holds the shaders; empty otherwise.
std::filesystem::path installed_data_dir();

// The installed data folder, else the source tree: both hold shaders/,
// assets/ and scenes/.
std::filesystem::path data_dir();

// $BROWNOUT_SHADER_DIR if set, else data_dir()/shaders.
std::filesystem::path default_shader_dir();

// $BROWNOUT_ASSET_DIR if set, else data_dir()/assets.
std::filesystem::path default_assets_dir();

}  // namespace brownout::tools
