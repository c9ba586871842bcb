# engine/: the generic algorithms, header-only and on the standard library alone: the kernel
# concepts, the brute-force test, the output-sensitive engine (one file per phase), its stats and
# the seed's rows. exact/ and fast/ instantiate it with their kernels (docs/engine.md).
add_library(exactgrasp_engine INTERFACE)
exactgrasp_library(exactgrasp_engine engine)
