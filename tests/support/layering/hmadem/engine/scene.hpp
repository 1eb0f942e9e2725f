#pragma once
// Right: engine/ builds on core/.
#include "hmadem/core/particles.hpp"
