# warmup_project: `make demo` runs the main demo in the simulator, `make test` runs every test.
# Both install what is missing (Debian's ROS 1 packages, standalone-smach) and build a catkin
# workspace in ws/ (ignored by git) around this checkout. ROS runs on /usr/bin/python3.
SHELL := /bin/bash
PY := /usr/bin/python3
WS := $(CURDIR)/ws
SOURCE := source $(WS)/devel/setup.bash
# rviz when there is a display, headless when there is none; override with `make demo RVIZ=false`
RVIZ ?= $(if $(DISPLAY),true,false)
SPEED ?= 1
PACKAGE_PARTS := package.xml CMakeLists.txt setup.py src scripts launch rviz worlds test tools

.PHONY: demo test unit deps build bench eval eval-fresh clean
# make eval: every behaviour on EVAL_N scenes of each family from seed EVAL_SEED, figures into
# doc/results.md (the unit tests use seed 11; some failures found on seed 3 were fixed and
# kept as regression scenes, so judge a change on a fresh seed too: make eval EVAL_SEED=19)
EVAL_N ?= 200
EVAL_SEED ?= 3
EVAL_JOBS ?= 2
# make eval-fresh: the same, default methods only, from FRESH_SEED, a seed no behaviour was
# tuned on, into sections eval-BEHAVIOUR-fresh, each after its tuned one (a behaviour fixed on
# a failure found there makes it a tuning seed: move FRESH_SEED on, and say so in the note;
# 113, 127, 131 and 139 became such seeds, each with its regression scenes:
# `ls test/data/regression`)
FRESH_SEED ?= 149
RESULTS := $(CURDIR)/doc/results.md

deps:
	@bash tools/install_deps.sh

build: deps
	@# the package in the workspace is a folder of links to this checkout's parts: a link to
	@# the whole checkout would contain ws/ itself, and ROS's file search would loop through it
	@mkdir -p $(WS)/src/warmup_project
	@for part in $(PACKAGE_PARTS); do ln -sfn $(CURDIR)/$$part $(WS)/src/warmup_project/$$part; done
	@cd $(WS) && catkin_make -DPYTHON_EXECUTABLE=$(PY) > $(WS)/build.log 2>&1 \
	  || { tail -n 40 $(WS)/build.log; echo "catkin_make failed, see $(WS)/build.log"; exit 1; }
	@echo "built $(WS) (log: $(WS)/build.log)"

demo: build
	@$(SOURCE) && roslaunch warmup_project fsm.launch rviz:=$(RVIZ) speed:=$(SPEED)

test: build
	@$(SOURCE) && $(PY) tools/run_tests.py $(TEST_ARGS)

unit:
	@$(PY) tools/run_tests.py --unit-only

bench: build
	@$(SOURCE) && $(PY) tools/bench.py --results $(RESULTS)

eval: build
	@mkdir -p artifacts
	@$(SOURCE) && for b in square wall person obstacles fsm; do \
	  m=""; case $$b in person) m="--method baseline";; wall) m="--method corners";; \
	    obstacles) m="--method field --method field2017";; esac; \
	  $(PY) scripts/evaluate $$b --n $(EVAL_N) --seed $(EVAL_SEED) --jobs $(EVAL_JOBS) \
	    --out artifacts/eval/$$b --results $(RESULTS) $$m > artifacts/eval_$$b.md || exit 1; \
	  echo "eval $$b: artifacts/eval/$$b/summary.md"; done

eval-fresh: build
	@mkdir -p artifacts
	@$(SOURCE) && for b in square wall person obstacles fsm; do \
	  $(PY) scripts/evaluate $$b --n $(EVAL_N) --seed $(FRESH_SEED) --jobs $(EVAL_JOBS) \
	    --out artifacts/eval_fresh/$$b --results $(RESULTS) --section eval-$$b-fresh \
	    > artifacts/eval_fresh_$$b.md || exit 1; \
	  echo "eval-fresh $$b: artifacts/eval_fresh/$$b/summary.md"; done

clean:
	rm -rf $(WS) artifacts
