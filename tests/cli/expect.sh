#!/usr/bin/env bash
# Runs a command and checks its exit code and output.
# usage: expect.sh EXIT_CODE REGEX command [args...]
set -u
expected=$1
pattern=$2
shift 2
output=$("$@" 2>&1)
code=$?
printf '%s\n' "$output"
if [ "$code" != "$expected" ]; then
  echo "expect.sh: expected exit code $expected, got $code from: $*"
  exit 1
fi
if ! printf '%s\n' "$output" | grep -qE -- "$pattern"; then
  echo "expect.sh: the output does not match /$pattern/"
  exit 1
fi
