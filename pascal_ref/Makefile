# Pascal reference of transformation T35 (Free Pascal 3.2, default mode).
#
#   make -C pascal_ref            build the unit and the programs into build/
#   make -C pascal_ref layout     run t35_layout, write build/layout.txt
#   make -C pascal_ref arctan     run t35_arctan_check, write build/arctan.txt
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

PROGRAMS := $(BUILD)/t35_layout $(BUILD)/t35_arctan_check

.PHONY: all layout arctan clean

all: $(BUILD)/t35.ppu $(PROGRAMS)

$(BUILD):
	mkdir -p $(BUILD)

$(BUILD)/t35.ppu: t35.pas | $(BUILD)
	$(FPC) $(FPCFLAGS) $(FPCOUT) t35.pas

$(BUILD)/%: %.pas $(BUILD)/t35.ppu | $(BUILD)
	$(FPC) $(FPCFLAGS) $(FPCOUT) $<

layout: $(BUILD)/layout.txt

$(BUILD)/layout.txt: $(BUILD)/t35_layout
	$(BUILD)/t35_layout > $@.tmp && mv $@.tmp $@

arctan: $(BUILD)/arctan.txt

$(BUILD)/arctan.txt: $(BUILD)/t35_arctan_check
	$(BUILD)/t35_arctan_check > $@.tmp && mv $@.tmp $@

clean:
	rm -rf $(BUILD)
