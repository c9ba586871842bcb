# api/: the public header exactgrasp/exactgrasp.hpp (the few calls a user needs) and the umbrella
# target exactgrasp::exactgrasp, which brings every library with it (docs/library.md).
add_library(exactgrasp_api src/exactgrasp.cpp)
exactgrasp_library(exactgrasp_api exactgrasp)
target_link_libraries(exactgrasp_api PUBLIC exactgrasp_exact exactgrasp_fast exactgrasp_verify exactgrasp_fuzz)
