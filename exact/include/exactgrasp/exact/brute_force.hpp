// Moved to engine/ (exactgrasp/engine/brute_force.hpp); this path is kept for code written before the move.
#pragma once
#include "exactgrasp/engine/brute_force.hpp"
