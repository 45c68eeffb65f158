# all_collected SIM_JSON: true when the sim's summary says every marble was collected
# (sourced by the scenario scripts).
all_collected() {
  local c t
  c="$(grep -o '"marbles_collected":[0-9]*' "$1" | tail -1 | cut -d: -f2)"
  t="$(grep -o '"marbles_total":[0-9]*' "$1" | tail -1 | cut -d: -f2)"
  [ -n "$t" ] && [ "$c" = "$t" ]
}
