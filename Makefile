# Single entry point. Every target installs what it needs first (make deps), so a fresh Debian 12
# machine goes from clone to running demo with `make demo` and to a tested build with `make test`.
SHELL := /bin/bash
.SHELLFLAGS := -o pipefail -c
WS := catkin_ws
DEVEL := $(WS)/devel/lib/tillage_sim
# Debian's catkin needs the system python (a pyenv shim earlier on PATH lacks catkin_pkg).
ROSPATH := env PATH=/usr/bin:$$PATH
CATKIN := $(ROSPATH) catkin_make -C $(WS) -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release
JOBS ?= 2
OUT ?= results
# RVIZ=1: `make deps` (and every target, which runs it first) installs rviz as well.
RVIZ ?= 0
# Our sources as the compiler names them: through the package view catkin_ws/src/tillage_sim (see
# docs/layout.md) or, for headers reached by a real path, at the root.
OURS := ^$(CURDIR)(/$(WS)/src/tillage_sim)?/(src|tests)/

.PHONY: deps build demo test sanitize bench stability descriptions cli-docs calibrate validate accuracy studies clean help

help:
	@echo "make demo    - install deps, build, run the plough pass headless, print its metrics, draw its pictures"
	@echo "make test    - install deps, build, run all gtest + rostest tests and catkin_lint"
	@echo "make sanitize - the unit tests built with AddressSanitizer + UndefinedBehaviorSanitizer (own workspace $(SAN_WS))"
	@echo "make deps RVIZ=1 - also install rviz (for rviz:=true on the launch files)"
	@echo "make bench   - throughput benchmarks (DEM core vs LIGGGHTS)"
	@echo "make stability - regenerate docs/stability.md (stiff and extreme cases)"
	@echo "make descriptions - regenerate urdf/ (tractor and implement URDF + STL) from config/"
	@echo "make cli-docs - regenerate docs/cli.md from the tools' --help"
	@echo "make calibrate - choose the parameters the papers do not print at our grain sizes, write docs/calibration.md"
	@echo "make validate - run the papers' conditions, write docs/validation.md (about 25 min on 2 cores, beds cached)"
	@echo "make accuracy - every scenario at several resolutions, write docs/accuracy.md (hours on 2 cores)"
	@echo "make studies - the papers' designed experiments run point by point and fitted, write docs/studies.md (a day on 2 cores)"

deps:
	@RVIZ=$(RVIZ) bash tools/install_deps.sh

build: deps
	@mkdir -p $(WS)
	@# catkin_make's own status: an old tillage_run left by an earlier build must not pass for a new one.
	@$(CATKIN) -j$(JOBS) 2>&1 | tee $(WS)/build.log | { grep -E "error|warning|Built target|\[ *[0-9]+%\] Linking" || true; }; \
	  test $${PIPESTATUS[0]} -eq 0 -a -x $(DEVEL)/tillage_run || { echo "build: FAILED (see $(WS)/build.log)"; exit 1; }
	@if grep -E "$(OURS).*warning:" $(WS)/build.log; then echo "build: warnings in our code"; exit 1; fi
	@echo "build: OK ($(DEVEL))"

demo: build
	@rm -rf $(OUT)/demo
	@$(DEVEL)/tillage_run config/scenarios/in_situ_plough.yaml --profile quick --out $(OUT)/demo --bed-cache $(OUT)/bed_cache \
	  --vtk-every 0.35
	@$(ROSPATH) python3 tools/first_look.py $(OUT)/demo
	@echo "demo: seed 000's in-situ inversion plough at its optimum (200 mm, 5.75 km/h), quick profile"
	@echo "demo: outputs in $(CURDIR)/$(OUT)/demo (metrics.json, timeseries.csv, loads.png, first_look.png, run.pvd for ParaView);"
	@echo "demo: prepared beds cached in $(CURDIR)/$(OUT)/bed_cache"

test: build
	@rm -rf $(WS)/build/test_results
	@$(CATKIN) -j$(JOBS) tests 2>&1 | tee $(WS)/build-tests.log | { grep -E "error|warning:" || true; }; \
	  test $${PIPESTATUS[0]} -eq 0 || { echo "test: building the tests FAILED (see $(WS)/build-tests.log)"; \
	  echo "tests: 0 passed, 1 failed"; exit 1; }
	@if grep -E "$(OURS).*warning:" $(WS)/build-tests.log; then echo "test: warnings in our code"; echo "tests: 0 passed, 1 failed"; exit 1; fi
	@$(CATKIN) -j1 run_tests > $(WS)/run_tests.log 2>&1 || true
	@grep -E "^\[ *(RUN|OK|FAILED|PASSED) *\]|FAILURE|rostest" $(WS)/run_tests.log | grep -v "RUN" | tail -n 60 || true
	@bash tools/run_catkin_lint.sh $(WS)/build/test_results/tillage_sim/catkin_lint.xml || true
	@$(ROSPATH) python3 tools/test_summary.py $(WS)/build/test_results

# The unit tests (no master needed) in a workspace of their own, built with ASan and UBSan at -O1;
# any report ends its test. Ends with `sanitize: N passed, N failed`.
SAN_WS := catkin_ws_sanitize
sanitize: deps
	@# The same folder of links as $(WS)'s package view (test_package_form checks its form).
	@rm -rf $(SAN_WS)/src/tillage_sim && mkdir -p $(SAN_WS)/src/tillage_sim && cp -P $(WS)/src/tillage_sim/* $(SAN_WS)/src/tillage_sim/
	@$(ROSPATH) catkin_make -C $(SAN_WS) -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Sanitize -j$(JOBS) \
	  unit_tests 2>&1 | tee $(SAN_WS)/build.log | { grep -E "error|Linking CXX executable" || true; }; \
	  test $${PIPESTATUS[0]} -eq 0 || { echo "sanitize: building FAILED (see $(SAN_WS)/build.log)"; echo "sanitize: 0 passed, 1 failed"; exit 1; }
	@bash tools/run_sanitized_tests.sh $(SAN_WS)/devel/lib/tillage_sim

bench: build
	@bash bench/run_bench.sh

stability: build
	@$(DEVEL)/tillage_stability --out docs/stability.md

descriptions: build
	@find urdf -name '*.urdf' -delete; rm -rf urdf/meshes
	@$(DEVEL)/tillage_implement_gen config/machine/tractor.yaml config/implements/*.yaml --out urdf

cli-docs: build
	@$(ROSPATH) python3 tools/cli_docs.py --bin $(DEVEL)

# Runs are kept in results/validation and results/accuracy: a second call only runs what is missing
# or changed, and the report step alone rewrites the page from the stored outputs.
calibrate: build
	@$(ROSPATH) python3 tools/calibrate.py run; status=$$?; \
	  $(ROSPATH) python3 tools/calibrate.py report || exit 1; exit $$status

validate: build
	@$(ROSPATH) python3 tools/validate.py run; status=$$?; \
	  $(ROSPATH) python3 tools/validate.py report || exit 1; exit $$status

accuracy: build
	@$(ROSPATH) python3 tools/accuracy.py run; status=$$?; \
	  $(ROSPATH) python3 tools/accuracy.py report || exit 1; exit $$status

# Runs are kept in results/studies and recorded in docs/runs/studies: a second call runs only the
# points missing or from another build. The page is written from whatever has run.
studies: build
	@$(ROSPATH) python3 tools/studies.py run; status=$$?; \
	  $(ROSPATH) python3 tools/studies.py report || exit 1; exit $$status

clean:
	rm -rf $(WS)/build $(WS)/devel $(WS)/src/CMakeLists.txt $(SAN_WS) $(OUT)
