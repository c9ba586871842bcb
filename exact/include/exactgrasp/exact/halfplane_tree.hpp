// Moved to engine/ (exactgrasp/engine/halfplane_tree.hpp); this path is kept for code written before the move.
#pragma once
#include "exactgrasp/engine/halfplane_tree.hpp"
