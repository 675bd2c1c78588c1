# Sourced by kernel_resources.sh and kernel_ptx.sh (not run on its own): what both need to
# recompile one translation unit of a Ninja build and to name its SPH pass kernels.
#   compile_command BUILD TARGET SOURCE OBJECT  prints TARGET's compile command for SOURCE.cpp,
#                                               writing OBJECT, without dependency-file flags
#   pass_operator MANGLED                       prints the operator struct the kernel runs ("" if none)
#   pass_closures MANGLED                       prints the closure structs in its type
# Names come from the mangled symbol (c++filt gives up on the longest ones, such as the rates
# pass with every two-phase closure): a struct of include/ appears there as <length><name>.
compile_command() {
  local build=$1 target=$2 source=$3 object=$4 cmd
  cmd=$( (cd "$build" && ninja -t commands "$target") | grep -m1 -- "$source.cpp" |
         sed "s/-MD -MT [^ ]* -MF [^ ]*//; s|-o [^ ]*\.o|-o $object|" || true)
  [ -n "$cmd" ] || { echo "no compile command for $source.cpp in $build's target $target" >&2; return 2; }
  echo "$cmd"
}
pass_ops=$(grep -rhoE "^struct [a-z_0-9]+" include/twophase_sph/operators | cut -d' ' -f2 | sort -u)
pass_closure_names=$(grep -rhoE "^struct [a-z_0-9]+" include/twophase_sph/closures | cut -d' ' -f2 | sort -u)
pass_operator() {
  local op="" o
  for o in $pass_ops; do if [[ $1 == *"${#o}$o"* ]]; then op=$o; fi; done
  echo "$op"
}
pass_closures() {
  local used="" c
  for c in $pass_closure_names; do if [[ $1 == *"${#c}$c"[IE]* ]]; then used+="$c "; fi; done
  echo "$used"
}
