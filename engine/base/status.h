/* status.h - the one error convention of libancf.
 *
 * Every function that can fail returns an int status (ANCF_OK = 0) and, on
 * failure, fills an ancf_error with a message that says what went wrong, where
 * (YAML file:line:column when it comes from a case file) and what to try.
 * ANCF_CALL propagates a status; ancf_fail() records the message.
 * No global state: the error record is always passed explicitly.
 */
#ifndef ANCF_STATUS_H
#define ANCF_STATUS_H

#include <stdarg.h>

/* The values are the exit codes of the `ancf` command (README.md, `ancf
 * --help`); each is distinct. */
enum ancf_status {
  ANCF_OK = 0,
  ANCF_ERR_SOLVE = 1,     /* a solve stopped (no convergence, singular, NaN,
                             interrupted); outputs hold every converged step */
  ANCF_ERR_INPUT = 2,     /* bad case file or argument: nothing was computed   */
  ANCF_ERR_COMPARE = 3,   /* a result out of tolerance: a reference table
                             (ancf compare), the case's stability bounds, or
                             an unstable static state (require_stable)     */
  ANCF_ERR_IO = 4,        /* a file could not be written or read                */
  ANCF_ERR_MEMORY = 5,    /* allocation failed                                  */
  ANCF_ERR_INTERNAL = 6   /* a bug: an invariant of the library was violated    */
};

#define ANCF_ERROR_MESSAGE_SIZE 2048

typedef struct ancf_error {
  int code;
  char message[ANCF_ERROR_MESSAGE_SIZE];
} ancf_error;

/* Records code and a printf-style message in err (if err is not NULL) and
 * returns code, so that `return ancf_fail(err, ANCF_ERR_INPUT, "...")` reads. */
int ancf_fail(ancf_error *err, int code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Propagates a non-zero status from a call. */
#define ANCF_CALL(expr)            \
  do {                             \
    int ancf_rc_ = (expr);         \
    if (ancf_rc_ != ANCF_OK)       \
      return ancf_rc_;             \
  } while (0)

#endif
