/* maxrss CMD [ARGS...]: run CMD and print its peak resident set size in
 * KiB on standard error ("maxrss: N"); exits with CMD's status. For the
 * test that a study's memory does not grow with its variants. */
#define _DEFAULT_SOURCE
#include <stdio.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

int main(int argc, char **argv) {
  struct rusage ru;
  int status;
  pid_t pid;
  if (argc < 2) {
    fprintf(stderr, "usage: maxrss CMD [ARGS...]\n");
    return 2;
  }
  if ((pid = fork()) < 0)
    return 2;
  if (pid == 0) {
    execvp(argv[1], argv + 1);
    _exit(127);
  }
  if (wait4(pid, &status, 0, &ru) < 0)
    return 2;
  fprintf(stderr, "maxrss: %ld\n", ru.ru_maxrss);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}
