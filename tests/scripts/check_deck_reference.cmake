# docs/deck-reference.md must equal the output of `cesf deck-reference`
# (regenerate it with `make docs-deck-reference`).
execute_process(COMMAND ${CESF} deck-reference RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cesf deck-reference failed with ${rc}")
endif()
file(READ ${DOC} doc)
if(NOT doc STREQUAL out)
  message(FATAL_ERROR "docs/deck-reference.md is out of date: run `make docs-deck-reference`")
endif()
