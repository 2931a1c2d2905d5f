#!/usr/bin/env bash
# Prints docs/drivers.md's table "What the viewers show": runs the viewer tests
# (tests/drivers_vector/viewers_test.cpp: every sample, 512 and 2048 px wide, each vector driver in
# each viewer, against the png driver) and collects the rows they print.
# Usage: tests/drivers_vector/viewer_table.sh [BUILD_DIR]   (default build/; takes 10-30 min)
set -uo pipefail
build="${1:-build}"
out="$("$build/catoptric_tests" --gtest_filter='*VectorViewers*' 2>&1)"; status=$?
echo "| scene | width | driver | viewer | > 16/255 off | same at depth 0 | excess | mean | within 4/255 |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
grep '^viewer-table: |' <<<"$out" | sed 's/^viewer-table: //'
grep '^viewer-table: skipped' <<<"$out" | sed 's/^viewer-table: /\n/' | sort -u
[ $status -eq 0 ] || { echo; echo "(the viewer tests failed: see $build/catoptric_tests --gtest_filter='*VectorViewers*')"; }
exit $status
