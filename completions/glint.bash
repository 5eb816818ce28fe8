# bash completion for glint (installed as share/bash-completion/completions/glint).
# Commands, each command's flags, and files: scenes for the positionals, images for -o.

_glint() {
  local cur prev cmd i
  COMPREPLY=()
  cur="${COMP_WORDS[COMP_CWORD]}"
  prev="${COMP_WORDS[COMP_CWORD-1]}"
  local commands="render batch sweep check deps serve format expand help"
  local scene_flags="--set -I --include-dir --werror --allow-outside --max-includes
    --max-source-bytes --max-expression-work --max-triangles"
  local render_flags="$scene_flags --threads --ocio --display --view --colorspace --bit-depth
    --png-compression --debug-layers --debug-light -q --quiet -v --verbose"

  cmd=""
  for ((i = 1; i < COMP_CWORD; i++)); do
    case "${COMP_WORDS[i]}" in
      -*) ;;
      *) cmd="${COMP_WORDS[i]}"; break ;;
    esac
  done

  if [[ -z "$cmd" ]]; then
    COMPREPLY=($(compgen -W "$commands --version --help" -- "$cur"))
    return 0
  fi

  case "$prev" in
    -o|--output|--sheet|--report|--manifest)
      COMPREPLY=($(compgen -f -- "$cur")); return 0 ;;
    --ocio)
      COMPREPLY=($(compgen -f -- "$cur")); return 0 ;;
    -I|--include-dir)
      COMPREPLY=($(compgen -d -- "$cur")); return 0 ;;
    --bit-depth)
      COMPREPLY=($(compgen -W "8 16 32" -- "$cur")); return 0 ;;
    --png-compression)
      COMPREPLY=($(compgen -W "0 1 2 3 4 5 6 7 8 9" -- "$cur")); return 0 ;;
    --set|--param|--display|--view|--colorspace|--debug-light|--threads|-j|--jobs|--shard|\
    --port|--bind|--max-*)
      return 0 ;;
  esac

  local flags
  case "$cmd" in
    render) flags="-o --output --mkdir $render_flags" ;;
    batch) flags="-o --output -j --jobs --force --report --shard $render_flags" ;;
    sweep) flags="--param --zip -o --output --sheet --manifest -j --jobs --force --no-reshade
      $render_flags" ;;
    check) flags="$scene_flags --ocio -q --quiet" ;;
    deps) flags="--set" ;;
    serve) flags="--port --bind --open --ocio --display --view --threads" ;;
    format) flags="--check -i --in-place" ;;
    expand) flags="$scene_flags" ;;
    help) COMPREPLY=($(compgen -W "$commands" -- "$cur")); return 0 ;;
    *) return 0 ;;
  esac
  if [[ "$cur" == -* ]]; then
    COMPREPLY=($(compgen -W "$flags --help" -- "$cur"))
  else
    # Scenes (.glint, .gltf, .glb) and folders; no extglob needed.
    local f
    while IFS= read -r f; do
      case "$f" in *.glint|*.gltf|*.glb) COMPREPLY+=("$f") ;; esac
    done < <(compgen -f -- "$cur")
    COMPREPLY+=($(compgen -d -- "$cur"))
  fi
  return 0
}

complete -o filenames -o bashdefault -F _glint glint
