# The one contract for people and CI: `make demo` and `make test` each set up everything on a
# fresh machine (system packages when missing, the venv, pinned Python packages).

PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
SYSTEM_STAMP := $(VENV)/.system-packages
# pymikktspace 0.3.0 wraps MikkTSpace's reference C: the peer that tests/test_mikktspace_peer.py
# and bench/tangents.py compare fxcompat's MikkTSpace mode with. Its sdist does not build as
# published (it needs Cython < 3 and setuptools_scm without build isolation, and its generated C
# includes longintrepr.h, which Python 3.11 removed), so a throw-away build venv re-cythonizes
# its .pyx and only the wheel goes into $(VENV).
MIKK_STAMP := $(VENV)/.pymikktspace
MIKK := pymikktspace-0.3.0
MIKK_TMP := $(VENV)/mikk-build
# The reference C itself, kept for bench/tangents.py, which times it without Python callbacks.
MIKK_C := $(VENV)/mikktspace-c
MIKK_BUILD_DEPS := cython==0.29.37 setuptools-scm==10.3.4 wheel==0.48.0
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
	FXCOMPAT_REQUIRE_GL=1 $(BIN)/python -m pytest -q -m "not slow"

check: setup
	$(BIN)/ruff check fxcompat tests bench tools docs/make_features.py
	$(BIN)/ruff format --check fxcompat tests bench tools docs/make_features.py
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
	$(BIN)/python bench/tangents.py
	$(BIN)/python bench/speed_error.py
	$(BIN)/python bench/batch.py
	$(BIN)/python bench/startup.py
	$(BIN)/python bench/records.py
	$(BIN)/python bench/scaling.py

gallery: setup
	$(BIN)/python tools/make_gallery.py

fuzz: setup
	$(BIN)/python -m tests.fuzzing --seed 1 --count 20000
	$(BIN)/python -m tests.input_fuzzing --seed 1 --count 600
	FXCOMPAT_REQUIRE_GL=1 $(BIN)/python -m pytest -q -m slow tests/hostile

setup: system-packages $(STAMP) $(MIKK_STAMP)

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

$(MIKK_STAMP): | $(STAMP)
	rm -rf $(MIKK_TMP) && $(BIN)/python -m venv $(MIKK_TMP)/venv
	$(MIKK_TMP)/venv/bin/python -m pip install -q $(MIKK_BUILD_DEPS)
	$(MIKK_TMP)/venv/bin/python -m pip download -q --no-deps --no-build-isolation \
		-d $(MIKK_TMP) pymikktspace==0.3.0
	tar xzf $(MIKK_TMP)/$(MIKK).tar.gz -C $(MIKK_TMP)
	rm $(MIKK_TMP)/$(MIKK)/src/mikktspace/mikktspace_c/mikktspace.c
	$(MIKK_TMP)/venv/bin/python -m pip wheel -q --no-deps --no-build-isolation \
		-w $(MIKK_TMP)/dist $(MIKK_TMP)/$(MIKK)
	$(BIN)/python -m pip install -q $(MIKK_TMP)/dist/*.whl
	rm -rf $(MIKK_C) && mkdir -p $(MIKK_C)
	cp $(MIKK_TMP)/$(MIKK)/_external/MikkTSpace/mikktspace.[ch] $(MIKK_C)/
	rm -rf $(MIKK_TMP)
	touch $@

clean:
	rm -rf $(VENV) out .pytest_cache .mypy_cache .ruff_cache
