/* blas.c - see blas.h. The library is found among those already loaded
 * (dlopen with RTLD_NOLOAD: nothing new is loaded, and it works whether
 * libancf was linked into the program or opened by Python's cffi with
 * local symbols); OpenBLAS is libopenblas.so.0 with its openblas_* calls,
 * anything else is named by the file that serves dgemm_. */
#define _GNU_SOURCE
#include "engine/linalg/blas.h"

#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

typedef void (*blas_set_fn)(int);
typedef int (*blas_get_fn)(void);
typedef char *(*blas_config_fn)(void);

/* A function of a loaded library, or NULL (memcpy: ISO C has no cast from
 * an object pointer to a function pointer). */
static void *blas_loaded(const char *file) {
  return dlopen(file, RTLD_LAZY | RTLD_NOLOAD);
}

static void blas_symbol(void *lib, const char *name, void *fn, size_t size) {
  void *p = lib ? dlsym(lib, name) : NULL;
  memset(fn, 0, size);
  if (p)
    memcpy(fn, &p, size);
}

void ancf_blas_query(ancf_blas_info *info) {
  memset(info, 0, sizeof *info);
  info->threads = 1;
  void *ob = blas_loaded("libopenblas.so.0");
  blas_get_fn get;
  blas_config_fn config;
  blas_symbol(ob, "openblas_get_num_threads", &get, sizeof get);
  blas_symbol(ob, "openblas_get_config", &config, sizeof config);
  if (get && config) {
    snprintf(info->name, sizeof info->name, "%s", config());
    info->threads = get();
    info->settable = 1;
  } else {
    void *lib = blas_loaded("libblas.so.3");
    void *gemm = lib ? dlsym(lib, "dgemm_") : NULL;
    Dl_info where;
    if (gemm && dladdr(gemm, &where) && where.dli_fname)
      snprintf(info->name, sizeof info->name, "%s (%s)",
               strstr(where.dli_fname, "/blas/") ? "reference BLAS"
                                                 : "BLAS",
               where.dli_fname);
    else
      snprintf(info->name, sizeof info->name, "none loaded");
    if (lib)
      dlclose(lib);
  }
  if (ob)
    dlclose(ob);
}

/* One thread: OpenBLAS's idle workers, started when it was loaded (one
 * per core), are stopped too (blas_thread_shutdown_; OpenBLAS starts them
 * again when a count above 1 is set and a call needs them). Idle, they
 * still cost: under an address-space limit a worker allocating its buffer
 * never returned, and the process hung at its exit joining it (measured
 * with `ulimit -v 120000`, tests/check_exit_codes.py); with them gone the
 * run's own out-of-memory ends it with exit 5. */
int ancf_blas_set_threads(int n) {
  void *ob = blas_loaded("libopenblas.so.0");
  blas_set_fn set;
  void (*shutdown)(void);
  blas_symbol(ob, "openblas_set_num_threads", &set, sizeof set);
  blas_symbol(ob, "blas_thread_shutdown_", &shutdown, sizeof shutdown);
  if (set)
    set(n);
  if (set && shutdown && n == 1)
    shutdown();
  if (ob)
    dlclose(ob);
  return set != NULL;
}

extern int omp_get_max_active_levels(void) __attribute__((weak));
extern void omp_set_max_active_levels(int) __attribute__((weak));

int ancf_openmp_serial_begin(void) {
  if (!omp_get_max_active_levels || !omp_set_max_active_levels)
    return -1;
  int old = omp_get_max_active_levels();
  omp_set_max_active_levels(0);
  return old;
}

void ancf_openmp_serial_end(int old) {
  if (old >= 0)
    omp_set_max_active_levels(old);
}
