# FZ_STATIC_CLI: link GSL, libyaml and libltdl into the flexzoo program
# statically when their static libraries are installed (Debian's -dev
# packages ship them); --disable-static-cli links them dynamically. The
# shared libflexzoo always links them dynamically. Why: the dynamic
# loader's work for these libraries is about 0.3 ms of every run, 5 % of
# the paper's five hinges (measured 5.25 -> 4.98 ms).
AC_DEFUN([FZ_STATIC_CLI], [
  AC_ARG_ENABLE([static-cli],
    [AS_HELP_STRING([--disable-static-cli],
      [link GSL, libyaml and libltdl into the flexzoo program dynamically
       (default: statically when their static libraries are installed)])],
    [fz_static_cli=$enableval], [fz_static_cli=auto])
  FZ_CLI_LIBS="$LTDL_LIBS $GSL_LIBS $YAML_LIBS"
  AS_IF([test "x$fz_static_cli" != xno], [
    # The archives by their full paths (libtool keeps those in place, where
    # it would move -Wl,-Bstatic ahead of the objects); -lm stays dynamic.
    fz_static=""
    for fz_l in $LTDL_LIBS $GSL_LIBS $YAML_LIBS; do
      case $fz_l in
      -lm) ;;
      -l*)
        fz_a=`$CC -print-file-name=lib${fz_l#-l}.a 2>/dev/null`
        AS_CASE([$fz_a], [/*], [fz_static="$fz_static $fz_a"],
                [fz_static="none"; break]) ;;
      esac
    done
    AC_MSG_CHECKING([whether GSL, libyaml and libltdl link statically])
    AS_IF([test "x$fz_static" = xnone], [fz_static=/nonexistent/lib.a])
    fz_save_LIBS=$LIBS
    LIBS="$fz_static $LIBS"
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
  ])
  AC_SUBST([FZ_CLI_LIBS])
])
