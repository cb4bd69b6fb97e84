# Pascal reference of transformation T35 (Free Pascal 3.2, default mode).
#
#   make -C pascal_ref            build the units and the programs into build/
#   make -C pascal_ref layout     run t35_layout: build/layout.txt, copied to
#                                 ../fixtures/layout/fpc_layout.txt (checked in)
#   make -C pascal_ref arctan     run t35_arctan_check, write build/arctan.txt
#   make -C pascal_ref check      build, run the layout and ARC_TAN checks
#   make -C pascal_ref points     regenerate ../fixtures/points/ (t35_points)
#   make -C pascal_ref golden     points, layout, then ../fixtures/golden/: every
#                                 md of ../fixtures/md/*.toml in both directions
#                                 and every solution (all) through t35_golden, and
#                                 the CP generator's files (DF_LIN, DF_CIRC, whole
#                                 CP moves on piap120) through t35_df_golden
#                                 (deterministic: CI diffs it)
#   make -C pascal_ref check-x87  fail if an object of the T35 units (build/t35*.o)
#                                 holds an x87 transcendental instruction or calls
#                                 the RTL's transcendental routines (check_x87.sh)
#   make -C pascal_ref math-check the portable math (t35_math.pas) against Rust's
#                                 libm, bit for bit, on the 1.76 million arguments
#                                 of ../tests/math/vectors.rs (needs cargo)
#   make -C pascal_ref clean      remove build/
#
# FPC ?= fpc selects the compiler: make -C pascal_ref FPC=/opt/fpc/bin/fpc
#
# FPCFLAGS (see README.md, "Building"):
#   -Cr    range checks: an index outside its Pascal bounds is runtime error 201
#   -Co    overflow checks on integer arithmetic (runtime error 215); this is why
#          TRF_CNT must wrap explicitly (t35-spec.md par. 2)
#   -Ci    I/O checks (FPC's default, made explicit)
#   -Ct    stack checks (runtime error 202)
#   -Sa    ASSERT statements are compiled in
#   -O2    the optimisation level the reference is measured and compared at
#   -gl    line info, so that a runtime error names the source line
#   -Sew   warnings stop the build: the reference stays warning-free
#   -vew   print errors and warnings
# No -M option: the unit is written for FPC's default mode (INTEGER = SmallInt).
# -FU/-FE put units (.ppu, .o) and executables into build/; -Fu finds t35.ppu there.

FPC      ?= fpc
FPCFLAGS ?= -Cr -Co -Ci -Ct -Sa -O2 -gl -Sew -vew
BUILD    := build
FPCOUT   := -FU$(BUILD) -FE$(BUILD) -Fu$(BUILD)

PROGRAMS := $(BUILD)/t35_layout $(BUILD)/t35_arctan_check $(BUILD)/t35_golden \
            $(BUILD)/t35_points $(BUILD)/t35_df_golden $(BUILD)/t35_math_check

# The golden files: every machine-data file directly in ../fixtures/md (not
# ../fixtures/md/invalid or examples), in name order.
MD_FILES := $(sort $(wildcard ../fixtures/md/*.toml))
MD_NAMES := $(notdir $(basename $(MD_FILES)))
POINTS   := ../fixtures/points
GOLDEN   := ../fixtures/golden
LAYOUT   := ../fixtures/layout

.PHONY: all layout arctan check points golden clean check-x87 math-check

all: $(BUILD)/t35.ppu $(BUILD)/t35_io.ppu $(BUILD)/t35_df.ppu $(PROGRAMS)

$(BUILD):
	mkdir -p $(BUILD)

# Unit T35 and the units of every solution and the nearest one, which it uses in
# its implementation (T35_NEAR -> T35_ALL -> T35_BERN, each using T35), and the
# portable math T35_MATH that they all use: one compilation builds all five.
# t35_bernstein.inc is generated with the Rust constants by
# ../tools/bernstein_matrix.py (checked in; CI re-runs it and diffs).
UNITS_SRC := t35.pas t35_near.pas t35_all.pas t35_bern.pas t35_bernstein.inc t35_math.pas

$(BUILD)/t35.ppu: $(UNITS_SRC) | $(BUILD)
	$(FPC) $(FPCFLAGS) $(FPCOUT) t35.pas

$(BUILD)/t35_io.ppu: t35_io.pas $(BUILD)/t35.ppu | $(BUILD)
	$(FPC) $(FPCFLAGS) $(FPCOUT) t35_io.pas

$(BUILD)/t35_df.ppu: t35_df.pas $(BUILD)/t35.ppu | $(BUILD)
	$(FPC) $(FPCFLAGS) $(FPCOUT) t35_df.pas

$(BUILD)/t35_golden $(BUILD)/t35_points: $(BUILD)/t35_io.ppu

$(BUILD)/t35_df_golden: $(BUILD)/t35_io.ppu $(BUILD)/t35_df.ppu

$(BUILD)/%: %.pas $(BUILD)/t35.ppu | $(BUILD)
	$(FPC) $(FPCFLAGS) $(FPCOUT) $<

layout: $(BUILD)/layout.txt
	mkdir -p $(LAYOUT)
	cp $(BUILD)/layout.txt $(LAYOUT)/fpc_layout.txt

$(BUILD)/layout.txt: $(BUILD)/t35_layout
	$(BUILD)/t35_layout > $@.tmp && mv $@.tmp $@

arctan: $(BUILD)/arctan.txt

$(BUILD)/arctan.txt: $(BUILD)/t35_arctan_check
	$(BUILD)/t35_arctan_check > $@.tmp && mv $@.tmp $@

# The checks of the reference itself: the layout dump must be the checked-in
# one (the Rust tests compare record/layout.rs with it), and the ARC_TAN dump must have
# its 107 cases, each three numbers.
check: all
	$(BUILD)/t35_layout > $(BUILD)/layout.txt
	diff -u $(LAYOUT)/fpc_layout.txt $(BUILD)/layout.txt
	$(BUILD)/t35_arctan_check > $(BUILD)/arctan.txt
	test "$$(wc -l < $(BUILD)/arctan.txt)" -eq 107
	test -z "$$(awk 'NF != 3' $(BUILD)/arctan.txt)"
	@echo "check: layout and ARC_TAN dumps OK"

points: $(BUILD)/t35_points
	mkdir -p $(POINTS)
	rm -f $(POINTS)/*_vtran.csv $(POINTS)/*_rtran.csv $(POINTS)/*_all.csv
	$(BUILD)/t35_points $(POINTS) $(MD_FILES)

golden: points layout $(BUILD)/t35_golden $(BUILD)/t35_arctan_check $(BUILD)/t35_df_golden
	mkdir -p $(GOLDEN)
	rm -f $(GOLDEN)/*_vtran.csv $(GOLDEN)/*_rtran.csv $(GOLDEN)/*_all.csv
	rm -f $(GOLDEN)/df_lin.csv $(GOLDEN)/df_circ.csv $(GOLDEN)/cp_moves_def.csv $(GOLDEN)/cp_moves.csv
	$(BUILD)/t35_df_golden $(GOLDEN) ../fixtures/md/piap120.toml
	$(BUILD)/t35_arctan_check > $(GOLDEN)/arctan.txt
	for m in $(MD_NAMES); do \
	  for d in vtran rtran all; do \
	    $(BUILD)/t35_golden ../fixtures/md/$$m.toml $$d $(POINTS)/$${m}_$$d.csv \
	      $(GOLDEN)/$${m}_$$d.csv || exit 1; \
	  done; \
	done

clean:
	rm -rf $(BUILD)

# No object of the T35 units and programs may compute with the x87's
# transcendental instructions, whose last bits differ between CPU vendors, or
# call the RTL routines built on them (README.md, "Portable math").
check-x87: all
	sh check_x87.sh $(BUILD)

# The portable math against the Rust libm crate, bit for bit: math-vectors
# (../tests/math/vectors.rs) writes the arguments and libm's results,
# t35_math_check recomputes every one with T35_MATH.
MATH_VECTORS := ../target/math_vectors.bin

math-check: $(BUILD)/t35_math_check
	cargo run --release -q --manifest-path ../Cargo.toml --bin math-vectors -- $(MATH_VECTORS)
	$(BUILD)/t35_math_check $(MATH_VECTORS)

# ==============================================================================================
# ffi-harness: the Rust library librho3_trafo.so against this reference, in one process
# (t35_ffi_harness.pas). Belongs to the FFI work (crates/rho3-ffi, docs/ffi.md); it uses the
# units above but no other target depends on it.
#
#   cargo build --release -p rho3-ffi      # first: ../target/release/librho3_trafo.so
#   make -C pascal_ref ffi-harness         # builds build/ffi/t35_ffi_harness and runs it
#   make -C pascal_ref ffi-harness FFI_ARGS="--points /tmp/points"
#
# Unit T35 defines the C symbols of the Rust library itself (PUBLIC NAME 'TRAFO_GLOBAL',
# 'VTRANP35', ...), which would bind the harness's EXTERNAL 'rho3_trafo' declarations to the
# Pascal code. So everything is compiled afresh into build/ffi without linking (-Cn), those
# symbols are renamed to PAS_<NAME> in the objects of the Pascal units (objcopy; the harness's
# own object keeps them: there they mean the Rust library), and build/ffi/ppas.sh links
# against the .so (rpath: RUST_LIBDIR).
# ==============================================================================================
FFI_BUILD   := $(BUILD)/ffi
RUST_LIBDIR ?= $(abspath ../target/release)
FFI_SYMS    := TRAFO_GLOBAL TRANS_ERR TRF_CNT VTRANP35 RTRANP35 TRAFO_INIT35 ARC_TAN \
               SET_LIMITS35 SET_ZERO35 rho3_md_load_toml rho3_trans_err_text
FFI_ARGS    ?=

.PHONY: ffi-harness

ffi-harness:
	@test -f $(RUST_LIBDIR)/librho3_trafo.so || \
	  { echo "ffi-harness: no $(RUST_LIBDIR)/librho3_trafo.so: cargo build --release -p rho3-ffi"; exit 1; }
	rm -rf $(FFI_BUILD)
	mkdir -p $(FFI_BUILD)
	$(FPC) $(FPCFLAGS) -Cn -FU$(FFI_BUILD) -FE$(FFI_BUILD) -Fl$(RUST_LIBDIR) \
	  -k-rpath=$(RUST_LIBDIR) t35_ffi_harness.pas
	for o in $(FFI_BUILD)/*.o; do \
	  [ "$$o" = "$(FFI_BUILD)/t35_ffi_harness.o" ] || \
	  objcopy $(foreach s,$(FFI_SYMS),--redefine-sym $(s)=PAS_$(s)) "$$o" || exit 1; \
	done
	sh $(FFI_BUILD)/ppas.sh
	$(FFI_BUILD)/t35_ffi_harness .. $(FFI_ARGS)
