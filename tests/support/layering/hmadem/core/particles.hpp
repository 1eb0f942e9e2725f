#pragma once
// Wrong on purpose (see ../../README.md): core/ includes a folder above it, and a relative path.
#include "../engine/scene.hpp"
#include "hmadem/engine/scene.hpp"
