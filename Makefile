# cae_explore: `make setup` once (idempotent), `make test` for everything CI checks.
SHELL := /bin/bash
ENV := tools/env.sh

.PHONY: setup test test-unit test-py38 test-ros bench demo clean

setup:
	tools/setup.sh

test: setup
	tools/run_tests.sh

test-unit: setup
	$(ENV) python -m pytest -q test

test-py38: setup
	tools/run_tests.sh py38

test-ros: setup
	tools/run_tests.sh ros

demo: setup
	tools/demo.sh

bench: setup
	$(ENV) python bench/bench_sim.py

clean:
	rm -rf build .venv .venv38
