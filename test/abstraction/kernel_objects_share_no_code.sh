#!/bin/sh
# Fails if an object file of the particle kernel defines a weak or unique symbol other than the
# exception-handling personality reference (which is data, the same in every build).
status=0
for object in "$@"; do
  shared=$(nm -C --defined-only "$object" | awk '$2 ~ /^[WVuw]$/ && $3 != "DW.ref.__gxx_personality_v0"')
  if [ -n "$shared" ]; then
    echo "$object defines code other files may share:" >&2
    echo "$shared" >&2
    status=1
  fi
  echo "$object: no shared code"
done
exit $status
