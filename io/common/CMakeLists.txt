# Shared by the readers: what a load returns, memory checks before allocating.
add_library(fivrs_io_common STATIC MemoryGuard.cpp MemoryGuard.h LoadResult.h)
fivrs_module_headers(fivrs_io_common io/common)
target_link_libraries(fivrs_io_common PUBLIC fivrs_core)
