# Browser tests of the HTML pages: Debian's Chromium driven by npm playwright-core
# (tests/js/html_check.mjs), pages opened from file:// (and once from a local static server). They fail, never
# skip, when chromium, node or the npm packages are missing. Screenshots: build/test-artifacts/html/.
set(SGV_HTML_ARTIFACTS ${PROJECT_BINARY_DIR}/test-artifacts/html)
set(_html_check ${PROJECT_SOURCE_DIR}/tests/js/html_check.mjs)

# A page for any GLB (the synthetic ones below; sgv export writes pages from groups itself).
add_executable(sgv_html_page ${CMAKE_CURRENT_LIST_DIR}/html_page.cpp)
target_link_libraries(sgv_html_page PRIVATE sgv_exporters)

# A hand-built GLB following the scene contract (docs/scene.md) (P4, four operations), plain and Draco-compressed.
add_test(NAME html_synthetic_glb
  COMMAND ${SGV_NODE} ${PROJECT_SOURCE_DIR}/tests/js/synthetic_glb.mjs ${SGV_HTML_ARTIFACTS}/synthetic.glb)
add_test(NAME html_synthetic_draco_glb
  COMMAND ${SGV_NODE} ${SGV_NODE_MODULES}/@gltf-transform/cli/bin/cli.js draco
          ${SGV_HTML_ARTIFACTS}/synthetic.glb ${SGV_HTML_ARTIFACTS}/synthetic-draco.glb)
add_test(NAME html_synthetic_pages
  COMMAND ${CMAKE_COMMAND} -E chdir ${SGV_HTML_ARTIFACTS} sh -c
          "$<TARGET_FILE:sgv_html_page> synthetic.glb synthetic.html && $<TARGET_FILE:sgv_html_page> synthetic-draco.glb synthetic-draco.html")
add_test(NAME html_browser_synthetic
  COMMAND ${SGV_NODE} ${_html_check} --artifacts ${SGV_HTML_ARTIFACTS} --expect-ops 4 --http
          ${SGV_HTML_ARTIFACTS}/synthetic.html)
add_test(NAME html_browser_synthetic_draco
  COMMAND ${SGV_NODE} ${_html_check} --artifacts ${SGV_HTML_ARTIFACTS} --expect-ops 4 --expect-draco
          ${SGV_HTML_ARTIFACTS}/synthetic-draco.html)
set_tests_properties(html_synthetic_glb PROPERTIES FIXTURES_SETUP html_glb LABELS html)
set_tests_properties(html_synthetic_draco_glb PROPERTIES FIXTURES_REQUIRED html_glb FIXTURES_SETUP html_draco_glb
                     LABELS html)
set_tests_properties(html_synthetic_pages PROPERTIES FIXTURES_REQUIRED "html_glb;html_draco_glb"
                     FIXTURES_SETUP html_pages LABELS html)
set_tests_properties(html_browser_synthetic html_browser_synthetic_draco PROPERTIES
                     FIXTURES_REQUIRED html_pages LABELS html TIMEOUT 300 RUN_SERIAL ON)

# The <model-viewer> example (samples/embed/, docs/embedding.md) on a local static server: every animation offered
# by its exact name, the chosen one plays, the Draco decoder comes from the site, no request goes elsewhere.
set(_embed_site ${PROJECT_BINARY_DIR}/test-artifacts/embed-site)
add_test(NAME html_embed_site
  COMMAND sh -c "bash '${PROJECT_SOURCE_DIR}/samples/embed/assemble.sh' '${_embed_site}' && cp '${SGV_HTML_ARTIFACTS}/synthetic.glb' '${SGV_HTML_ARTIFACTS}/synthetic-draco.glb' '${_embed_site}/'")
add_test(NAME html_browser_embed
  COMMAND ${SGV_NODE} ${PROJECT_SOURCE_DIR}/tests/js/embed_check.mjs --artifacts ${PROJECT_BINARY_DIR}/test-artifacts/embed
          ${_embed_site} synthetic.glb synthetic-draco.glb)
set_tests_properties(html_embed_site PROPERTIES FIXTURES_REQUIRED "html_glb;html_draco_glb" FIXTURES_SETUP html_embed
                     LABELS html)
set_tests_properties(html_browser_embed PROPERTIES FIXTURES_REQUIRED html_embed LABELS html TIMEOUT 300 RUN_SERIAL ON)

# Pages written by `sgv export` itself: P2_1/c in the default profile, Pnma in the web profile (Draco decoder
# inside the page); every operation of the group offered (orders from the International Tables: 4 and 8).
add_test(NAME html_export_pages
  COMMAND sh -c "mkdir -p '${SGV_HTML_ARTIFACTS}' && '$<TARGET_FILE:sgv>' export 14 -o '${SGV_HTML_ARTIFACTS}/p2_1c.html' && '$<TARGET_FILE:sgv>' export 62 --profile web -o '${SGV_HTML_ARTIFACTS}/pnma-web.html'")
add_test(NAME html_browser_export_p2_1c
  COMMAND ${SGV_NODE} ${_html_check} --artifacts ${SGV_HTML_ARTIFACTS} --expect-ops 4 ${SGV_HTML_ARTIFACTS}/p2_1c.html)
add_test(NAME html_browser_export_pnma_web
  COMMAND ${SGV_NODE} ${_html_check} --artifacts ${SGV_HTML_ARTIFACTS} --expect-ops 8 --expect-draco
          ${SGV_HTML_ARTIFACTS}/pnma-web.html)
set_tests_properties(html_export_pages PROPERTIES FIXTURES_SETUP html_export LABELS html)
set_tests_properties(html_browser_export_p2_1c html_browser_export_pnma_web PROPERTIES FIXTURES_REQUIRED html_export
                     LABELS html TIMEOUT 600 RUN_SERIAL ON)

# The wyckoff layer on the page (docs/wyckoff.md): the Wyckoff table of P2_1/c (4 special positions); clicking a
# position plays its collapse. (Fd-3m with the layer, 7000 nodes, takes longer than a screenshot's timeout in
# software WebGL.)
add_test(NAME html_export_wyckoff_pages
  COMMAND sh -c "mkdir -p '${SGV_HTML_ARTIFACTS}' && '$<TARGET_FILE:sgv>' export 14 --layers +wyckoff -o '${SGV_HTML_ARTIFACTS}/p2_1c-wyckoff.html'")
add_test(NAME html_browser_wyckoff_p2_1c
  COMMAND ${SGV_NODE} ${_html_check} --artifacts ${SGV_HTML_ARTIFACTS} --expect-ops 4 --expect-wyckoff 4
          ${SGV_HTML_ARTIFACTS}/p2_1c-wyckoff.html)
set_tests_properties(html_export_wyckoff_pages PROPERTIES FIXTURES_SETUP html_wyckoff LABELS html)
set_tests_properties(html_browser_wyckoff_p2_1c PROPERTIES FIXTURES_REQUIRED html_wyckoff LABELS html TIMEOUT 900
                     RUN_SERIAL ON)

# A magnetic structure on the page (docs/magnetic.md): LaMnO3 (Pn'ma', MAGNDATA via Dans_Diffraction) with its
# moments; the magnetic panel lists the 8 operations, the 4 primed ones with a prime, and explains the prime.
# With --mcif, every operation played from the panel draws its moment arrows (start, half way, end) as the test
# expands them from the mCIF itself (tests/js/moment_checks.mjs), here and for Sr3LiRuO6 (C2'/c', a hexagonal
# cell); the same check expecting no reversal must fail.
set(_mag_dir ${PROJECT_SOURCE_DIR}/tests/data/cifs-wild/dans_diffraction)
set(_sr3_mcif "${_mag_dir}/Sr3LiRuO6_C2'c'.mcif")
add_test(NAME html_export_magnetic_pages
  COMMAND sh -c "mkdir -p '${SGV_HTML_ARTIFACTS}' && '$<TARGET_FILE:sgv>' export --cif '${_mag_dir}/LaMnO3.mcif' -o '${SGV_HTML_ARTIFACTS}/lamno3-magnetic.html' && '$<TARGET_FILE:sgv>' export --cif \"${_sr3_mcif}\" -o '${SGV_HTML_ARTIFACTS}/sr3liruo6-magnetic.html'")
add_test(NAME html_browser_magnetic_lamno3
  COMMAND ${SGV_NODE} ${_html_check} --artifacts ${SGV_HTML_ARTIFACTS} --expect-ops 8 --expect-primed 4
          --mcif ${_mag_dir}/LaMnO3.mcif ${SGV_HTML_ARTIFACTS}/lamno3-magnetic.html)
add_test(NAME html_browser_moments_sr3liruo6
  COMMAND ${SGV_NODE} ${_html_check} --artifacts ${SGV_HTML_ARTIFACTS} --moments-only --mcif ${_sr3_mcif}
          ${SGV_HTML_ARTIFACTS}/sr3liruo6-magnetic.html)
add_test(NAME html_browser_moments_lamno3_no_reversal_fails
  COMMAND ${SGV_NODE} ${_html_check} --artifacts ${SGV_HTML_ARTIFACTS} --moments-only --mcif ${_mag_dir}/LaMnO3.mcif
          --perturb-moments no-reversal ${SGV_HTML_ARTIFACTS}/lamno3-magnetic.html)
set_tests_properties(html_export_magnetic_pages PROPERTIES FIXTURES_SETUP html_magnetic LABELS html)
set_tests_properties(html_browser_magnetic_lamno3 html_browser_moments_sr3liruo6
                     html_browser_moments_lamno3_no_reversal_fails PROPERTIES FIXTURES_REQUIRED html_magnetic
                     LABELS html TIMEOUT 900 RUN_SERIAL ON)
set_tests_properties(html_browser_moments_lamno3_no_reversal_fails PROPERTIES
                     PASS_REGULAR_EXPRESSION "FAIL moment arrow")

# What a reader does with a page (tests/js/reader_checks.mjs): on a structure page (alpha-quartz, expectations
# read from the CIF by the test itself) and a group page (Pnnn, origin choice 2: the title as ITA names the setting): title and
# formula, legend counts and toggles, tooltips on hover, click-to-play, fragment links, copy link, PNG,
# keyboard, dark theme, narrow layout. The quartz page also gets the general checks above.
set(_quartz_cif ${PROJECT_SOURCE_DIR}/tests/data/cifs/alpha-quartz_P3121_COD1526860.cif)
add_test(NAME html_reader_pages
  COMMAND sh -c "mkdir -p '${SGV_HTML_ARTIFACTS}' && '$<TARGET_FILE:sgv>' export --cif '${_quartz_cif}' -o '${SGV_HTML_ARTIFACTS}/quartz.html' && '$<TARGET_FILE:sgv>' export 48 -o '${SGV_HTML_ARTIFACTS}/pnnn.html'")
add_test(NAME html_browser_reader_quartz
  COMMAND ${SGV_NODE} ${_html_check} --artifacts ${SGV_HTML_ARTIFACTS} --expect-ops 6 --reader --cif ${_quartz_cif}
          ${SGV_HTML_ARTIFACTS}/quartz.html)
add_test(NAME html_browser_reader_pnnn
  COMMAND ${SGV_NODE} ${_html_check} --artifacts ${SGV_HTML_ARTIFACTS} --reader-only
          --expect-title "Pnnn (No. 48), origin choice 2" ${SGV_HTML_ARTIFACTS}/pnnn.html)
set_tests_properties(html_reader_pages PROPERTIES FIXTURES_SETUP html_reader LABELS html)
set_tests_properties(html_browser_reader_quartz html_browser_reader_pnnn PROPERTIES FIXTURES_REQUIRED html_reader
                     LABELS html TIMEOUT 900 RUN_SERIAL ON)

# The ITA diagram beside the 3D view (docs/diagrams.md, tests/js/diagram_checks.mjs): on P2_1/c, P4_2/mnm and Pm-3m,
# hovering a symbol read from the page's SVG lights its element in 3D, clicking it plays one of its operations,
# playing each operation of the list marks the symbols whose data-sgv-ops contain it; the general checks above
# (the 3D view still works) too. --no-diagram: a page without it.
add_test(NAME html_export_diagram_pages
  COMMAND sh -c "mkdir -p '${SGV_HTML_ARTIFACTS}' && '$<TARGET_FILE:sgv>' export 14 -o '${SGV_HTML_ARTIFACTS}/p2_1c-diagram.html' && '$<TARGET_FILE:sgv>' export 136 -o '${SGV_HTML_ARTIFACTS}/p4_2mnm-diagram.html' && '$<TARGET_FILE:sgv>' export 14 --no-diagram -o '${SGV_HTML_ARTIFACTS}/p2_1c-no-diagram.html' && '$<TARGET_FILE:sgv>' export 221 -o '${SGV_HTML_ARTIFACTS}/pm-3m-diagram.html'")
add_test(NAME html_browser_diagram_p2_1c
  COMMAND ${SGV_NODE} ${_html_check} --artifacts ${SGV_HTML_ARTIFACTS} --expect-ops 4 --diagram
          ${SGV_HTML_ARTIFACTS}/p2_1c-diagram.html)
add_test(NAME html_browser_diagram_p4_2mnm
  COMMAND ${SGV_NODE} ${_html_check} --artifacts ${SGV_HTML_ARTIFACTS} --expect-ops 16 --diagram
          ${SGV_HTML_ARTIFACTS}/p4_2mnm-diagram.html)
# Pm-3m: inclined axes drawn at their h = 0 points and data-only translates (an axis touching the cell at a corner).
add_test(NAME html_browser_diagram_pm_3m
  COMMAND ${SGV_NODE} ${_html_check} --artifacts ${SGV_HTML_ARTIFACTS} --expect-ops 48 --diagram
          ${SGV_HTML_ARTIFACTS}/pm-3m-diagram.html)
add_test(NAME html_browser_no_diagram_p2_1c
  COMMAND ${SGV_NODE} ${_html_check} --artifacts ${SGV_HTML_ARTIFACTS} --expect-ops 4 --expect-no-diagram
          ${SGV_HTML_ARTIFACTS}/p2_1c-no-diagram.html)
set_tests_properties(html_export_diagram_pages PROPERTIES FIXTURES_SETUP html_diagram LABELS html)
set_tests_properties(html_browser_diagram_p2_1c html_browser_diagram_p4_2mnm html_browser_diagram_pm_3m
                     html_browser_no_diagram_p2_1c
                     PROPERTIES FIXTURES_REQUIRED html_diagram LABELS html TIMEOUT 900 RUN_SERIAL ON)
# 48 operations clicked one by one in software WebGL: 8.5 min on a loaded machine.
set_tests_properties(html_browser_diagram_pm_3m PROPERTIES TIMEOUT 1800)

# What the page draws (tests/js/html_draw_check.mjs): Fd-3m in at most 300 WebGL draw calls per frame (static
# meshes instanced per geometry and material), and the drawn meshes and their world matrices equal to the GLB's
# own nodes and animation samplers evaluated by the test, at rest, while operations play (chosen by a click on
# their button and by a click on an element in the view), with a layer or a legend entry hidden and one element
# highlighted; P2_1/c with the wyckoff layer: each Wyckoff row draws only its loci and its collapse. Timings are
# printed, not asserted (docs/performance.md).
add_test(NAME html_export_draw_pages
  COMMAND sh -c "mkdir -p '${SGV_HTML_ARTIFACTS}' && '$<TARGET_FILE:sgv>' export 227 -o '${SGV_HTML_ARTIFACTS}/fd-3m.html' && '$<TARGET_FILE:sgv>' export 14 --layers +wyckoff -o '${SGV_HTML_ARTIFACTS}/p2_1c-wyckoff-draw.html'")
add_test(NAME html_browser_draw_calls_fd3m
  COMMAND ${SGV_NODE} ${PROJECT_SOURCE_DIR}/tests/js/html_draw_check.mjs --artifacts ${SGV_HTML_ARTIFACTS} --max-calls 300
          ${SGV_HTML_ARTIFACTS}/fd-3m.html)
add_test(NAME html_browser_draw_wyckoff_p2_1c
  COMMAND ${SGV_NODE} ${PROJECT_SOURCE_DIR}/tests/js/html_draw_check.mjs --artifacts ${SGV_HTML_ARTIFACTS} --max-calls 300
          --wyckoff ${SGV_HTML_ARTIFACTS}/p2_1c-wyckoff-draw.html)
set_tests_properties(html_export_draw_pages PROPERTIES FIXTURES_SETUP html_draw LABELS html)
set_tests_properties(html_browser_draw_calls_fd3m html_browser_draw_wyckoff_p2_1c PROPERTIES FIXTURES_REQUIRED html_draw
                     LABELS html TIMEOUT 900 RUN_SERIAL ON)
