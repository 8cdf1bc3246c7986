/* runner.c - the campaign runner of the Python package (python/ancf/
 * campaign.py, docs/campaigns.md) as the `ancf` command starts it:
 * `ancf sweep` becomes it (exec), `ancf bench --jobs N` runs it as a child
 * for the runs of its sweep.
 *
 * The interpreter is ANCF_PYTHON, else Debian's /usr/bin/python3 (the one
 * with python3-numpy, python3-yaml and python3-distributed; a python3
 * earlier on PATH may have none of them). The package is the build tree's
 * when this `ancf` is a build tree's (its folder holds CMakeCache.txt,
 * whose CMAKE_HOME_DIRECTORY names the sources: SOURCES/python goes first
 * on PYTHONPATH, and ANCF_LIBRARY names the build's libancf.so unless it is
 * set), else the installed one (cmake -DANCF_PYTHON=ON, docs/python.md).
 * The runner is told which `ancf` runs the runs: this one
 * (/proc/self/exe), with `--ancf PATH`.
 *
 * Missing pieces are clear errors (exit 2): no interpreter, or a package
 * that cannot be imported (the bootstrap below says which and what to
 * install).
 */
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "engine/cli/cli.h"

/* Imports the package and hands it the arguments; a missing package is a
 * message naming the interpreter and the fix, exit 2. */
static const char bootstrap[] =
    "import sys\n"
    "try:\n"
    "    from ancf import campaign\n"
    "except ImportError as e:\n"
    "    sys.stderr.write('ancf: the campaign runner needs the Python package "
    "ancf, which %s cannot import (%s); install it with the library "
    "(cmake -DANCF_PYTHON=ON, docs/python.md) or put its folder on "
    "PYTHONPATH; it needs python3-numpy, python3-cffi and python3-yaml "
    "(tools/install-deps.sh)\\n' % (sys.executable, e))\n"
    "    sys.exit(2)\n"
    "sys.exit(campaign.main(sys.argv[1:]))\n";

/* The folder of this executable (no trailing slash) into dir. */
static int self_dir(char *exe, size_t exe_size, char *dir, size_t dir_size) {
  ssize_t n = readlink("/proc/self/exe", exe, exe_size - 1);
  if (n <= 0)
    return -1;
  exe[n] = '\0';
  snprintf(dir, dir_size, "%s", exe);
  char *slash = strrchr(dir, '/');
  if (slash)
    *slash = '\0';
  return 0;
}

/* The sources of the build tree the executable is in (from its
 * CMakeCache.txt), or "" if it is not in one. */
static void build_tree_sources(const char *dir, char *src, size_t size) {
  char path[PATH_MAX + 32];
  snprintf(path, sizeof path, "%s/CMakeCache.txt", dir);
  src[0] = '\0';
  FILE *f = fopen(path, "r");
  if (!f)
    return;
  static const char key[] = "CMAKE_HOME_DIRECTORY:INTERNAL=";
  char line[PATH_MAX + 64];
  while (fgets(line, sizeof line, f))
    if (strncmp(line, key, sizeof key - 1) == 0) {
      line[strcspn(line, "\r\n")] = '\0';
      const char *value = line + sizeof key - 1;
      if (strlen(value) < size)
        memcpy(src, value, strlen(value) + 1);
      break;
    }
  fclose(f);
}

/* PYTHONPATH and ANCF_LIBRARY of a build tree's package. */
static void use_build_tree(const char *dir) {
  char src[PATH_MAX], pkg[PATH_MAX + 64], lib[PATH_MAX + 32];
  build_tree_sources(dir, src, sizeof src);
  if (!src[0])
    return;
  snprintf(pkg, sizeof pkg, "%s/python/ancf/campaign.py", src);
  if (access(pkg, R_OK) != 0)
    return;
  snprintf(pkg, sizeof pkg, "%s/python", src);
  const char *old = getenv("PYTHONPATH");
  if (old && old[0]) {
    size_t len = strlen(pkg) + strlen(old) + 2;
    char *both = malloc(len);
    if (!both)
      return;
    snprintf(both, len, "%s:%s", pkg, old);
    setenv("PYTHONPATH", both, 1);
    free(both);
  } else
    setenv("PYTHONPATH", pkg, 1);
  snprintf(lib, sizeof lib, "%s/libancf.so", dir);
  if (!getenv("ANCF_LIBRARY") && access(lib, R_OK) == 0)
    setenv("ANCF_LIBRARY", lib, 1);
}

/* The argument vector: python -c BOOTSTRAP VERB ARGS... --ancf SELF. */
static char **runner_argv(const char *python, const char *verb,
                          const char *const *args, int nargs,
                          const char *self) {
  char **argv = calloc((size_t)nargs + 8, sizeof *argv);
  if (!argv)
    return NULL;
  int n = 0;
  argv[n++] = (char *)python;
  argv[n++] = (char *)"-c";
  argv[n++] = (char *)bootstrap;
  argv[n++] = (char *)verb;
  for (int i = 0; i < nargs; i++)
    argv[n++] = (char *)args[i];
  argv[n++] = (char *)"--ancf";
  argv[n++] = (char *)self;
  argv[n] = NULL;
  return argv;
}

static const char *runner_python(ancf_error *err) {
  const char *python = getenv("ANCF_PYTHON");
  if (!python || !python[0])
    python = "/usr/bin/python3";
  if (access(python, X_OK) != 0) {
    ancf_fail(err, ANCF_ERR_INPUT,
              "ancf: the campaign runner needs Python 3 (%s: %s); install "
              "Debian's python3 with python3-numpy, python3-cffi and "
              "python3-yaml (tools/install-deps.sh), or name another "
              "interpreter in ANCF_PYTHON",
              python, strerror(errno));
    return NULL;
  }
  return python;
}

/* What both verbs need before they start the runner: this binary's path
 * and folder, the interpreter and its argument vector (freed by the
 * caller). */
static int runner_prepare(const char *verb, const char *const *args,
                          int nargs, char dir[PATH_MAX], const char **python,
                          char ***argv, ancf_error *err) {
  char self[PATH_MAX];
  if (self_dir(self, PATH_MAX, dir, PATH_MAX) != 0)
    return ancf_fail(err, ANCF_ERR_INTERNAL,
                     "ancf: cannot read /proc/self/exe: %s", strerror(errno));
  *python = runner_python(err);
  if (!*python)
    return ANCF_ERR_INPUT;
  *argv = runner_argv(*python, verb, args, nargs, self);
  if (!*argv)
    return ancf_fail(err, ANCF_ERR_MEMORY, "out of memory");
  return ANCF_OK;
}

int cli_runner_exec(const char *verb, const char *const *args, int nargs,
                    ancf_error *err) {
  char dir[PATH_MAX], **argv;
  const char *python;
  ANCF_CALL(runner_prepare(verb, args, nargs, dir, &python, &argv, err));
  use_build_tree(dir);
  fflush(NULL);
  execv(python, argv);
  int e = errno;
  free(argv);
  return ancf_fail(err, ANCF_ERR_INPUT, "ancf: cannot start %s: %s", python,
                   strerror(e));
}

int cli_runner_run(const char *verb, const char *const *args, int nargs,
                   int *exit_status, ancf_error *err) {
  char dir[PATH_MAX], **argv;
  const char *python;
  ANCF_CALL(runner_prepare(verb, args, nargs, dir, &python, &argv, err));
  fflush(NULL);
  pid_t pid = fork();
  if (pid < 0) {
    free(argv);
    return ancf_fail(err, ANCF_ERR_MEMORY, "ancf: cannot fork: %s",
                     strerror(errno));
  }
  if (pid == 0) {
    use_build_tree(dir);
    execv(python, argv);
    fprintf(stderr, "ancf: cannot start %s: %s\n", python, strerror(errno));
    _exit(ANCF_ERR_INPUT);
  }
  free(argv);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR)
      return ancf_fail(err, ANCF_ERR_INTERNAL, "ancf: waitpid: %s",
                       strerror(errno));
  *exit_status = WIFEXITED(status) ? WEXITSTATUS(status)
                                   : 128 + WTERMSIG(status);
  return ANCF_OK;
}
