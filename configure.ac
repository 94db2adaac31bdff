AC_PREREQ([2.69])
AC_INIT([hardpoint], [0.1.0], [], [hardpoint])
AC_CONFIG_SRCDIR([src/engine/solve.c])
AC_CONFIG_HEADERS([config.h])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_MACRO_DIRS([m4])
AM_INIT_AUTOMAKE([1.14 foreign subdir-objects -Wall -Werror -Wno-portability parallel-tests])
AM_SILENT_RULES([yes])

AC_PROG_CC
AS_IF([test "x$ac_cv_prog_cc_c11" = xno],
      [AC_MSG_ERROR([a C11 compiler is needed: install the Debian package gcc])])
AM_PROG_AR
AC_PROG_AWK
AC_REQUIRE_AUX_FILE([tap-driver.sh])
AC_PROG_RANLIB
PKG_PROG_PKG_CONFIG

PKG_CHECK_MODULES([READLINE], [readline], [],
  [AC_MSG_ERROR([GNU readline not found: install the Debian package libreadline-dev])])
PKG_CHECK_MODULES([NCURSES], [ncursesw], [],
  [PKG_CHECK_MODULES([NCURSES], [ncurses], [],
    [AC_MSG_ERROR([ncurses not found: install the Debian package libncurses-dev])])])
PKG_CHECK_MODULES([NLOPT], [nlopt], [],
  [AC_MSG_ERROR([NLopt not found: install the Debian package libnlopt-dev])])
PKG_CHECK_MODULES([GSL], [gsl], [],
  [AC_MSG_ERROR([GSL not found: install the Debian package libgsl-dev])])
AC_SEARCH_LIBS([cos], [m])

AC_ARG_ENABLE([debug],
  [AS_HELP_STRING([--enable-debug], [strict warnings as errors (-Wshadow -Wconversion -Wmissing-prototypes -Werror ...)])],
  [], [enable_debug=no])
WARN_CFLAGS="-Wall -Wextra"
AS_IF([test "x$enable_debug" = xyes],
  [WARN_CFLAGS="$WARN_CFLAGS -Wshadow -Wconversion -Wmissing-prototypes -Wstrict-prototypes -Wpointer-arith -Werror"])
AC_SUBST([WARN_CFLAGS])

AC_ARG_ENABLE([sanitizers],
  [AS_HELP_STRING([--enable-sanitizers], [build with AddressSanitizer and UndefinedBehaviorSanitizer; make check then fails on any report])],
  [], [enable_sanitizers=no])
SANITIZE_CFLAGS=
AS_IF([test "x$enable_sanitizers" = xyes], [
  SANITIZE_CFLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
  hp_save_CFLAGS=$CFLAGS
  CFLAGS="$CFLAGS $SANITIZE_CFLAGS"
  AC_MSG_CHECKING([whether $CC builds and links with $SANITIZE_CFLAGS])
  AC_LINK_IFELSE([AC_LANG_PROGRAM([], [])], [AC_MSG_RESULT([yes])],
    [AC_MSG_RESULT([no])
     AC_MSG_ERROR([$CC cannot build with the sanitizers: use gcc, or for clang install the Debian package libclang-rt-14-dev])])
  CFLAGS=$hp_save_CFLAGS])
AC_SUBST([SANITIZE_CFLAGS])

AC_PATH_PROG([GNUPLOT], [gnuplot], [])
AC_PATH_PROG([TMUX], [tmux], [])
AC_PATH_PROG([PYTHON3], [python3], [])
AC_PATH_PROG([VALGRIND], [valgrind], [])
AC_SUBST([GNUPLOT])
AC_SUBST([TMUX])
AC_SUBST([PYTHON3])
AC_SUBST([VALGRIND])

AC_CONFIG_FILES([Makefile])
AC_OUTPUT
