# FZ_STATIC_CLI: link GSL, libyaml and libltdl into the flexzoo program
# statically when their static libraries are installed (Debian's -dev
# packages ship them); --disable-static-cli links them dynamically. The
# shared libflexzoo always links them dynamically. Why: the dynamic
# loader's work for these libraries is about 0.3 ms of every run, 5 % of
# the paper's five hinges (measured 5.25 -> 4.98 ms). A distribution that
# wants library updates (libyaml parses untrusted files) to reach the
# program without a rebuild passes --disable-static-cli.
AC_DEFUN([FZ_STATIC_CLI], [
  AC_ARG_ENABLE([static-cli],
    [AS_HELP_STRING([--disable-static-cli],
      [link GSL, libyaml and libltdl into the flexzoo program dynamically
       (default: statically when their static libraries are installed)])],
    [fz_static_cli=$enableval], [fz_static_cli=auto])
  FZ_CLI_LIBS="$LTDL_LIBS $GSL_LIBS $YAML_LIBS"
  AS_IF([test "x$fz_static_cli" != xno], [
    # The archives by their full paths (libtool keeps those in place, where
    # it would move -Wl,-Bstatic ahead of the objects), normalised so that
    # they do not name the compiler's version; -lm stays dynamic. Flags
    # other than -l (a -L of a library elsewhere) would not be honoured by
    # -print-file-name: then the libraries are linked dynamically.
    fz_static=""
    for fz_l in $LTDL_LIBS $GSL_LIBS $YAML_LIBS; do
      case $fz_l in
      -lm) ;;
      -l*)
        fz_a=`$CC -print-file-name=lib${fz_l#-l}.a 2>/dev/null`
        AS_CASE([$fz_a],
          [/*], [fz_d=`cd "${fz_a%/*}" 2>/dev/null && pwd -P`
                 AS_IF([test -n "$fz_d" && test -f "$fz_d/${fz_a##*/}"],
                   [fz_static="$fz_static $fz_d/${fz_a##*/}"],
                   [fz_static="none"; break])],
          [fz_static="none"; break]) ;;
      *) fz_static="none"; break ;;
      esac
    done
    AC_MSG_CHECKING([whether GSL, libyaml and libltdl link statically])
    AS_IF([test "x$fz_static" = xnone], [fz_static=/nonexistent/lib.a])
    fz_save_LIBS=$LIBS
    fz_save_CPPFLAGS=$CPPFLAGS
    LIBS="$fz_static $LIBS"
    CPPFLAGS="$CPPFLAGS $GSL_CFLAGS $YAML_CFLAGS"
    AC_LINK_IFELSE([AC_LANG_PROGRAM([[
#include <gsl/gsl_integration.h>
#include <ltdl.h>
#include <yaml.h>]], [[
yaml_parser_t p;
gsl_integration_glfixed_table *t = gsl_integration_glfixed_table_alloc(4);
gsl_integration_glfixed_table_free(t);
yaml_parser_initialize(&p);
yaml_parser_delete(&p);
return lt_dlinit();]])],
      [AC_MSG_RESULT([yes]); FZ_CLI_LIBS="$fz_static"; fz_static_cli=yes],
      [AC_MSG_RESULT([no])
       AS_IF([test "x$fz_static_cli" = xyes],
         [AC_MSG_ERROR([--enable-static-cli: static GSL, libyaml or libltdl not found])])
       fz_static_cli=no])
    LIBS=$fz_save_LIBS
    CPPFLAGS=$fz_save_CPPFLAGS
  ])
  AC_SUBST([FZ_CLI_LIBS])
])
