# The planning web UI (TypeScript, Vite, three.js, uPlot). `npm ci` installs
# the packages the committed lockfile pins, then Vite builds the page into
# the build tree, where a mirsplan-server run from the build tree finds it;
# `cmake --install` puts it in share/mirsplan/web (component Runtime).
find_program(MIRSPLAN_NPM npm)
if(NOT MIRSPLAN_NPM)
  message(FATAL_ERROR "npm not found: install Debian's nodejs (docker/install-deps.sh does), "
                      "or configure with -DMIRSPLAN_BUILD_WEB=OFF")
endif()

set(WEB_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(MIRSPLAN_WEB_DIST ${CMAKE_CURRENT_BINARY_DIR}/dist CACHE INTERNAL "the built web UI")
file(GLOB_RECURSE WEB_INPUTS CONFIGURE_DEPENDS
  ${WEB_DIR}/src/* ${WEB_DIR}/public/* ${WEB_DIR}/index.html ${WEB_DIR}/*.config.ts
  ${WEB_DIR}/tsconfig*.json)
list(FILTER WEB_INPUTS EXCLUDE REGEX "\\.test\\.ts$")

# npm writes node_modules/.package-lock.json on every install: the stamp.
add_custom_command(OUTPUT ${WEB_DIR}/node_modules/.package-lock.json
  COMMAND ${MIRSPLAN_NPM} ci --no-audit --no-fund --loglevel=error
  DEPENDS ${WEB_DIR}/package.json ${WEB_DIR}/package-lock.json
  WORKING_DIRECTORY ${WEB_DIR}
  COMMENT "npm ci in clients/web (from package-lock.json)"
  VERBATIM)
add_custom_command(OUTPUT ${MIRSPLAN_WEB_DIST}/index.html
  COMMAND ${MIRSPLAN_NPM} run --silent build -- --outDir ${MIRSPLAN_WEB_DIST} --emptyOutDir
          --logLevel warn
  DEPENDS ${WEB_DIR}/node_modules/.package-lock.json ${WEB_INPUTS}
  WORKING_DIRECTORY ${WEB_DIR}
  COMMENT "Building the web UI (tsc, vite) into ${MIRSPLAN_WEB_DIST}"
  VERBATIM)
add_custom_target(mirsplan_web ALL DEPENDS ${MIRSPLAN_WEB_DIST}/index.html)

install(DIRECTORY ${MIRSPLAN_WEB_DIST}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/mirsplan/web
        COMPONENT Runtime)
