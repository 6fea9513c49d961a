# FZ_CHECK_MPI: ./configure --with-mpi builds `flexzoo run` for MPI (Open
# MPI or MPICH): mpirun -n R flexzoo run hands a study's variants out over
# R ranks. The flags come from pkg-config (ompi-c, mpich) or, failing
# that, from the mpicc wrapper (Open MPI's -showme, MPICH's -show). The
# plain build needs no MPI; only the program links it, never libflexzoo.
AC_DEFUN([FZ_CHECK_MPI], [
  AC_ARG_WITH([mpi],
    [AS_HELP_STRING([--with-mpi],
      [run studies over MPI ranks (Open MPI or MPICH; default no)])],
    [], [with_mpi=no])
  fz_mpi=no
  if test "x$with_mpi" != xno; then
    PKG_CHECK_MODULES([MPI], [ompi-c], [fz_mpi=yes],
      [PKG_CHECK_MODULES([MPI], [mpich], [fz_mpi=yes], [fz_mpi=no])])
    if test "x$fz_mpi" = xno; then
      AC_PATH_PROGS([MPICC], [mpicc])
      if test -n "$MPICC"; then
        if MPI_CFLAGS=`$MPICC -showme:compile 2>/dev/null` &&
           MPI_LIBS=`$MPICC -showme:link 2>/dev/null`; then
          fz_mpi=yes
        elif fz_show=`$MPICC -show 2>/dev/null`; then
          # MPICH: "gcc -I... -L... -lmpi": the compiler's own name aside.
          fz_show=`echo "$fz_show" | sed 's/^[[^ ]]* //'`
          MPI_CFLAGS=`echo " $fz_show" | tr ' ' '\n' | grep '^-I' | tr '\n' ' '`
          MPI_LIBS=`echo " $fz_show" | tr ' ' '\n' | grep '^-[[LlW]]' | tr '\n' ' '`
          fz_mpi=yes
        fi
      fi
    fi
    if test "x$fz_mpi" = xyes; then
      fz_save_CFLAGS=$CFLAGS
      fz_save_LIBS=$LIBS
      CFLAGS="$CFLAGS $MPI_CFLAGS"
      LIBS="$MPI_LIBS $LIBS"
      AC_LINK_IFELSE([AC_LANG_PROGRAM([[#include <mpi.h>]],
          [[int p; MPI_Init_thread(0, 0, MPI_THREAD_FUNNELED, &p);]])],
        [], [fz_mpi=no])
      CFLAGS=$fz_save_CFLAGS
      LIBS=$fz_save_LIBS
    fi
    if test "x$fz_mpi" = xno; then
      AC_MSG_ERROR([--with-mpi: no usable MPI found: install the Debian packages libopenmpi-dev and openmpi-bin (or libmpich-dev and mpich)])
    fi
    AC_DEFINE([FZ_HAVE_MPI], [1], [flexzoo run spreads studies over MPI ranks])
    AC_PATH_PROGS([MPIRUN], [mpirun mpiexec])
  fi
  AC_SUBST([MPI_CFLAGS])
  AC_SUBST([MPI_LIBS])
])
