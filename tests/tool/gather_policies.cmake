# Copies each trained agent's best actor to the file name rcdpr compare expects.
file(MAKE_DIRECTORY ${POLICIES})
foreach(pair "tau:tau" "end-to-end:end-to-end" "slider:slider" "tension:tension-priors" "tension-slider:tension-slider"
             "tau-dagger:tau-dagger" "tau-fine-tuned:tau-finetuned" "priors-dagger:tension-priors-dagger" "slider-dagger:tension-slider-dagger")
  string(REPLACE ":" ";" parts "${pair}")
  list(GET parts 0 from)
  list(GET parts 1 to)
  file(COPY_FILE ${AGENTS}/${from}/best.policy ${POLICIES}/${to}.policy)
endforeach()
