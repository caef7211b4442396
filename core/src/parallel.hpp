// OpenMP, or its one-thread stand-ins when the engine is built without it.
#pragma once

#ifdef DLSM_HAVE_OPENMP
#include <omp.h>
#else
inline int omp_get_thread_num() { return 0; }
inline int omp_get_max_threads() { return 1; }
inline int omp_get_num_threads() { return 1; }
#endif
