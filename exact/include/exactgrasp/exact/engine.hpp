// Moved to engine/ (exactgrasp/engine/engine.hpp); this path is kept for code written before the move.
#pragma once
#include "exactgrasp/engine/engine.hpp"
