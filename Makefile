# The one contract for people and CI: `make demo` and `make test` each set up everything on a
# fresh machine (system packages when missing, the venv, pinned Python packages).

PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
SYSTEM_STAMP := $(VENV)/.system-packages
# Debian packages: EGL + Mesa (llvmpipe) for headless OpenGL, glslangValidator for checking GLSL.
APT_PACKAGES := libegl1 libegl-mesa0 libgl1-mesa-dri libgbm1 glslang-tools spirv-cross

DEMO_ARGS := render effects/NormalMap.fx --model models/sphere.obj \
	--texture ColorMap=textures/brick_color.png --texture NormalMap=textures/brick_normal.png \
	--size 512x512 -o out/NormalMap.png --timings

.PHONY: demo test check pytest update-golden bench fuzz setup system-packages clean gallery

demo: setup
	$(BIN)/fxcompat $(DEMO_ARGS)

test: setup check pytest

pytest: setup
	FXCOMPAT_REQUIRE_GL=1 $(BIN)/python -m pytest -q

check: setup
	$(BIN)/ruff check fxcompat tests bench models textures
	$(BIN)/ruff format --check fxcompat tests bench models textures
	$(BIN)/mypy

update-golden: setup
	$(BIN)/python -m pytest -q --update-golden

bench: setup
	@command -v spirv-cross >/dev/null || { if [ "$$(id -u)" = 0 ]; then SUDO=; else SUDO=sudo; fi; \
		$$SUDO apt-get update -q && $$SUDO apt-get install -y -q spirv-cross; }
	$(BIN)/python -m pip install -q -e '.[bench]'
	$(BIN)/python bench/translate.py
	$(BIN)/python bench/corpus.py
	$(BIN)/python bench/frontend.py
	$(BIN)/python bench/preprocess.py
	$(BIN)/python bench/runtime.py
	$(BIN)/python bench/speed_error.py
	$(BIN)/python bench/batch.py

gallery: setup
	$(BIN)/python scenes/make_gallery.py

fuzz: setup
	$(BIN)/python -m tests.fuzzing --seed 1 --count 20000

setup: system-packages $(STAMP)

system-packages: $(SYSTEM_STAMP)

$(SYSTEM_STAMP):
	@missing=""; for p in $(APT_PACKAGES); do \
		dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
		echo "installing system packages:$$missing"; \
		if [ "$$(id -u)" = 0 ]; then SUDO=; else SUDO=sudo; fi; \
		$$SUDO apt-get update -q && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -q $$missing; \
	fi
	@mkdir -p $(VENV) && touch $@

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -e '.[test,dev]'
	touch $@

clean:
	rm -rf $(VENV) out .pytest_cache .mypy_cache .ruff_cache
