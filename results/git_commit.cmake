# Run at build time (not configure time) by the graspsim_git_commit target: writes
# ${OUT}/graspsim_git_commit.h with the commit the sources are at, "-dirty" when they differ
# from it, and rewrites it only when that changes, so that an unchanged tree rebuilds nothing.
execute_process(COMMAND git describe --always --dirty --abbrev=12 WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE failed)
if(failed OR NOT commit)
  set(commit "unknown")  # not a git checkout (a source tarball)
endif()
file(WRITE ${OUT}/graspsim_git_commit.h.tmp "#define GRASPSIM_GIT_COMMIT \"${commit}\"\n")
file(COPY_FILE ${OUT}/graspsim_git_commit.h.tmp ${OUT}/graspsim_git_commit.h ONLY_IF_DIFFERENT)
