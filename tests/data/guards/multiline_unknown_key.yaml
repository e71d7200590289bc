# Regression (fuzz_scenario_loader finding): a quoted key with a blank line inside holds a
# newline; the unknown-key message echoed it and was no longer one line.
? 'nam

  e'
: x
