dnl rwycap: runway-capacity simulator (configure script source)
AC_PREREQ([2.69])
AC_INIT([rwycap], [0.1.0], [], [rwycap])
AC_CONFIG_SRCDIR([src/engine.c])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_MACRO_DIRS([m4])
AC_CONFIG_HEADERS([config.h])
AM_INIT_AUTOMAKE([1.15 foreign subdir-objects -Wall -Werror silent-rules])
AM_SILENT_RULES([yes])

AC_PROG_CC
AM_PROG_AR
AC_PROG_RANLIB
AC_PROG_SED
PKG_PROG_PKG_CONFIG

AC_SYS_LARGEFILE
AC_SEARCH_LIBS([sqrt], [m])
AC_SEARCH_LIBS([pthread_create], [pthread], [],
  [AC_MSG_ERROR([POSIX threads are required])])
AC_CHECK_FUNCS([sysconf])

dnl ---- libraries (Debian package names in brackets) -------------------------
dnl The model library needs GSL only; the program adds inih for scenario files.
PKG_CHECK_MODULES([GSL], [gsl >= 2.5], [],
  [AC_MSG_ERROR([GSL not found (Debian: libgsl-dev)])])
PKG_CHECK_MODULES([INIH], [inih], [],
  [AC_MSG_ERROR([inih not found (Debian: libinih-dev)])])
dnl The live view and the renderer (later parts) need these; checked now so a
dnl machine that builds today builds them tomorrow.
PKG_CHECK_MODULES([NCURSES], [ncursesw >= 6], [],
  [AC_MSG_ERROR([ncursesw not found (Debian: libncurses-dev)])])
PKG_CHECK_MODULES([CAIRO], [cairo >= 1.14], [],
  [AC_MSG_ERROR([Cairo not found (Debian: libcairo2-dev)])])
PKG_CHECK_MODULES([PANGOCAIRO], [pangocairo >= 1.40], [],
  [AC_MSG_ERROR([Pango/Cairo not found (Debian: libpango1.0-dev)])])
PKG_CHECK_MODULES([PNG], [libpng >= 1.6], [],
  [AC_MSG_ERROR([libpng not found (Debian: libpng-dev)])])

dnl ---- options ----------------------------------------------------------------
AC_ARG_WITH([mpi],
  [AS_HELP_STRING([--with-mpi],
    [build `rwycap sweep` for mpirun with Open MPI (Debian: libopenmpi-dev) @<:@default=no@:>@])],
  [with_mpi=$withval], [with_mpi=no])
AS_IF([test "x$with_mpi" != xno], [
  PKG_CHECK_MODULES([MPI], [ompi-c], [],
    [AC_MSG_ERROR([--with-mpi: Open MPI not found (Debian: libopenmpi-dev openmpi-bin)])])
  AC_DEFINE([HAVE_MPI], [1], [Define to build the sweep for mpirun.])
  with_mpi=yes
])
AM_CONDITIONAL([HAVE_MPI], [test "x$with_mpi" = xyes])
AC_SUBST([with_mpi])
AC_PATH_PROG([MPIRUN], [mpirun], [])

AC_ARG_ENABLE([sanitizers],
  [AS_HELP_STRING([--enable-sanitizers],
    [build with AddressSanitizer and UndefinedBehaviorSanitizer @<:@default=no@:>@])],
  [enable_sanitizers=$enableval], [enable_sanitizers=no])
AC_ARG_ENABLE([werror],
  [AS_HELP_STRING([--enable-werror],
    [treat compiler warnings as errors (CI does) @<:@default=no@:>@])],
  [enable_werror=$enableval], [enable_werror=no])

WARN_CFLAGS="-Wall -Wextra -Wshadow -Wpointer-arith -Wstrict-prototypes \
-Wmissing-prototypes -Wformat=2 -Wundef -Wvla -Wcast-align -Wwrite-strings \
-Wno-unused-parameter"
AS_IF([test "x$enable_werror" = xyes], [WARN_CFLAGS="$WARN_CFLAGS -Werror"])
AC_SUBST([WARN_CFLAGS])

SAN_CFLAGS=""
SAN_LDFLAGS=""
AS_IF([test "x$enable_sanitizers" = xyes], [
  # float-cast-overflow: a number read from a file cast to an integer out
  # of range is undefined, and GCC leaves it out of "undefined"
  SAN_CFLAGS="-fsanitize=address,undefined,float-cast-overflow \
-fno-sanitize-recover=undefined,float-cast-overflow -fno-omit-frame-pointer"
  SAN_LDFLAGS="-fsanitize=address,undefined,float-cast-overflow"
])
AC_SUBST([SAN_CFLAGS])
AC_SUBST([SAN_LDFLAGS])

AC_CONFIG_FILES([Makefile])
AC_OUTPUT

AC_MSG_NOTICE([
  rwycap $PACKAGE_VERSION configured
  ----------------------------------
  compiler:        $CC $CFLAGS
  warnings:        $WARN_CFLAGS
  sanitizers:      $enable_sanitizers
  MPI sweeps:      $with_mpi${MPIRUN:+ ($MPIRUN)}
  GSL:             $($PKG_CONFIG --modversion gsl)
  inih:            $($PKG_CONFIG --modversion inih)
  ncursesw:        $($PKG_CONFIG --modversion ncursesw)
  Cairo:           $($PKG_CONFIG --modversion cairo)
  Pango/Cairo:     $($PKG_CONFIG --modversion pangocairo)
  libpng:          $($PKG_CONFIG --modversion libpng)
  install prefix:  $prefix
])
