// Moved to engine/ (exactgrasp/engine/engine_frame.hpp); this path is kept for code written before the move.
#pragma once
#include "exactgrasp/engine/engine_frame.hpp"
