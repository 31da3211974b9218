#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs granulargas into a temporary prefix and builds a host program
# against it seven ways: pkg-config shared, pkg-config static, find_package
# shared, find_package static (GSL and FFTW found as imported targets), a
# static Fortran host compiling the binding's installed sources, a shared Fortran host
# through granulargas-fortran.pc and the installed module, and a Fortran
# host through find_package(granulargas COMPONENTS fortran). Each must link and
# run; the shared ones must resolve against the installed SONAME.
# (grep without -q in pipelines: -q closes the pipe early and pipefail
# would report the writer's SIGPIPE.)
# Usage: run_install_test.sh BUILD_DIR SOURCE_DIR VERSION
set -euo pipefail
build=$1 src=$2 version=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > /dev/null
libdir=$(dirname "$(find "$prefix" -name libgranulargas.so.0 | head -n 1)")
export PKG_CONFIG_PATH=$libdir/pkgconfig
soname=libgranulargas.so.${version%%.*}

got=$(pkg-config --modversion granulargas)
[ "$got" = "$version" ] || { echo "pkg-config reports $got, expected $version"; exit 1; }
echo "pkg-config --modversion granulargas: $got"

expect_shared() {  # the program needs the SONAME and loads it from the prefix
  readelf -d "$1" | grep "NEEDED.*\[$soname\]" > /dev/null || { echo "$1 does not need $soname"; exit 1; }
  ldd "$1" | grep "$soname => $libdir/$soname" > /dev/null || { ldd "$1"; echo "$1 not resolved to $libdir"; exit 1; }
}
expect_static() {  # no libgranulargas at run time, and no C++ runtime added by hand
  if readelf -d "$1" | grep "NEEDED.*libgranulargas" > /dev/null; then echo "$1 links libgranulargas dynamically"; exit 1; fi
  nm "$1" | grep " T gg_sim_create$" > /dev/null || { echo "$1 lacks gg_sim_create"; exit 1; }
}
# pkg-config --static --libs gives "-L... -lgranulargas <private libs>";
# -Bstatic around -lgranulargas picks the archive over the shared library.
static_libs() {
  pkg-config --static --libs granulargas | sed 's/-lgranulargas/-Wl,-Bstatic -lgranulargas -Wl,-Bdynamic/'
}

echo "== pkg-config, shared"
cc -std=c99 -o "$work/pc_shared" "$src/tests/install/consumer.c" \
   $(pkg-config --cflags --libs granulargas) -lm -Wl,-rpath,"$libdir"
expect_shared "$work/pc_shared"
"$work/pc_shared"

echo "== pkg-config, static"
cc -std=c99 -o "$work/pc_static" "$src/tests/install/consumer.c" \
   $(pkg-config --cflags granulargas) $(static_libs)
expect_static "$work/pc_static"
"$work/pc_static"

# The archive's dependencies are imported targets (found by the package's
# config wherever they live), not bare library names.
grep -h "INTERFACE_LINK_LIBRARIES" "$libdir"/cmake/granulargas/granulargasTargets.cmake \
  | grep "GSL::gsl;PkgConfig::FFTW" > /dev/null \
  || { echo "granulargas_static does not name GSL::gsl and PkgConfig::FFTW"; exit 1; }
for kind in shared static; do
  echo "== find_package, $kind"
  flag=OFF; [ $kind = static ] && flag=ON
  cmake -S "$src/tests/install" -B "$work/fp_$kind" -DCMAKE_PREFIX_PATH="$prefix" \
        -DCONSUMER_STATIC=$flag > /dev/null
  cmake --build "$work/fp_$kind" > /dev/null
  if [ $kind = shared ]; then expect_shared "$work/fp_$kind/consumer"; else expect_static "$work/fp_$kind/consumer"; fi
  "$work/fp_$kind/consumer"
done

moddir=$(pkg-config --variable=moddir granulargas-fortran)
for f in granulargas.mod granulargas_c.mod granulargas_table.mod granulargas.f90 granulargas_c.f90 \
         granulargas_table.f90 handle_table.c; do
  [ -f "$moddir/$f" ] || { echo "$f not installed in $moddir"; exit 1; }
done
echo "== Fortran host, static, pkg-config (the installed sources, rebuilt: every include file is there)"
( cd "$work" && gfortran -std=f2008 -Wall -Werror -c "$moddir/granulargas_c.f90" "$moddir/granulargas_table.f90" \
    "$moddir/granulargas.f90" "$src/tests/install/consumer.f90" \
  && cc -std=c99 -Wall -Werror -c $(pkg-config --cflags granulargas) "$moddir/handle_table.c" )
gfortran -o "$work/fortran_static" "$work/granulargas_c.o" "$work/granulargas_table.o" "$work/granulargas.o" \
    "$work/handle_table.o" "$work/consumer.o" $(static_libs) -pthread
expect_static "$work/fortran_static"
"$work/fortran_static"
echo "== Fortran host, shared, pkg-config granulargas-fortran (the installed module)"
( cd "$work" && gfortran -std=f2008 -o fortran_reference "$src/bindings/fortran/examples/reference.f90" \
    $(pkg-config --cflags --libs granulargas-fortran) -Wl,-rpath,"$libdir" )
expect_shared "$work/fortran_reference"
"$work/fortran_reference" > "$work/fortran_reference.txt"
grep "^observed_collisions 20000$" "$work/fortran_reference.txt" > /dev/null \
  || { cat "$work/fortran_reference.txt"; echo "the installed Fortran reference scenario misbehaved"; exit 1; }
# The mixture scenario: collision records and the 0.3 procedures of the installed module.
( cd "$work" && gfortran -std=f2008 -o fortran_reference_mixture "$src/bindings/fortran/examples/reference_mixture.f90" \
    $(pkg-config --cflags --libs granulargas-fortran) -Wl,-rpath,"$libdir" )
"$work/fortran_reference_mixture" > "$work/fortran_reference_mixture.txt"
grep "^collisions 10000$" "$work/fortran_reference_mixture.txt" > /dev/null \
  || { cat "$work/fortran_reference_mixture.txt"; echo "the installed Fortran mixture scenario misbehaved"; exit 1; }

echo "== Fortran host, find_package(granulargas COMPONENTS fortran)"
cmake -S "$src/tests/install/fortran" -B "$work/fp_fortran" -DCMAKE_PREFIX_PATH="$prefix" > /dev/null
cmake --build "$work/fp_fortran" > /dev/null
expect_shared "$work/fp_fortran/consumer"
"$work/fp_fortran/consumer"

echo "== the granulargas program, its man page, analysis package, paper plans and examples"
if [ -x "$prefix/bin/granulargas" ]; then
  found=$(ldd "$prefix/bin/granulargas" | awk -v so="$soname" '$1 == so {print $3}')
  [ -n "$found" ] && [ "$(readlink -f "$found")" = "$(readlink -f "$libdir/$soname")" ] \
    || { ldd "$prefix/bin/granulargas"; echo "granulargas not resolved to $libdir (RPATH \$ORIGIN/../lib)"; exit 1; }
  "$prefix/bin/granulargas" --version
  for f in share/man/man1/granulargas.1 share/doc/granulargas/program.md \
           share/doc/granulargas/program_outputs.md share/doc/granulargas/program_sweeps.md \
           share/doc/granulargas/program_paper.md share/doc/granulargas/program_guarantees.md \
           share/granulargas/python/granulargas_analysis/plot.py share/granulargas/python/granulargas/__init__.py \
           share/granulargas/paper/plan.toml share/granulargas/paper/quick.toml \
           share/granulargas/examples/fig1.toml share/granulargas/examples/fig6_sweep.toml; do
    [ -f "$prefix/$f" ] || { echo "not installed: $f"; exit 1; }
  done
  "$prefix/bin/granulargas" run "$prefix/share/granulargas/examples/fig6_sweep.toml" --check > /dev/null 2>&1 \
    && { echo "a sweep file passed as a scene"; exit 1; }
  "$prefix/bin/granulargas" run "$prefix/share/granulargas/examples/fig1.toml" --check > /dev/null
  # The installed plan, found beside the installed program, from outside the source tree.
  ( cd "$work" && "$prefix/bin/granulargas" paper --check --quick | tail -1 | grep -q "^12 campaigns" ) \
    || { echo "the installed program does not read its installed quick plan"; exit 1; }
fi
echo "install test: 7 hosts linked and ran"
