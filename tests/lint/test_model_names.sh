#!/usr/bin/env bash
# No analysis, study, command or report section looks a model or one of its
# variables up by name: outside src/models/ they ask for roles (model.h).
# Help and example texts may name them; what is checked is the code that
# branches on a name: a comparison with a model's name, and a lookup of a
# parameter, state or output by a literal name.
top=${1:?usage: test_model_names.sh SOURCE_DIR}
cd "$top" || exit 2
bad=$(grep -rnE \
  -e '->name, *"(somieski|gear5d|landing)"' \
  -e 'shm_model_(param|state|output)_index\([^,]*, *"' \
  -e 'shm_params_(set|lookup)\([^,]*, *"[A-Za-z_]+"' \
  src --include='*.c' --include='*.h' | grep -v '^src/models/')
if [ -n "$bad" ]; then
  echo "model or variable names looked up outside src/models/ (use roles, include/shimmy/model.h):"
  echo "$bad"
  echo "0 passed, 1 failed"
  exit 1
fi
echo "no model or variable name looked up outside src/models/"
echo "1 passed, 0 failed"
