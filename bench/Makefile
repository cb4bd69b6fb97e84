# The harnesses of bench/peers.sh (run that script; it builds everything through this file).
#
#   make -C bench OUT=../target/peers       builds into OUT:
#     peers_rust        bench/c/peers_t35.c + ../target/release/librho3_trafo.a (cargo first)
#     peers_pascal      bench/c/peers_t35.c + libt35_pas.so, the reference with its own FPCFLAGS
#     peers_pascal_o3   bench/c/peers_t35.c + libt35_pas_o3.so, the reference with -O3, no checks
#     peers_kdl         bench/kdl/peers_kdl.cpp + Orocos KDL (Debian liborocos-kdl-dev)
#
# The reference's flags are read from pascal_ref/Makefile, so they cannot drift.
OUT      ?= ../target/peers
CC       ?= cc
CXX      ?= g++
FPC      ?= fpc
CFLAGS   ?= -std=c99 -O2 -Wall -Wextra -Werror -pedantic
CXXFLAGS ?= -std=c++14 -O2 -Wall -Wextra -Werror
REF_FPCFLAGS := $(shell sed -n 's/^FPCFLAGS *?= *//p' ../pascal_ref/Makefile)
O3_FPCFLAGS  := -O3
RUSTLIB  := ../target/release/librho3_trafo.a
INC      := -I../include -Ic
# Every unit of the reference (T35 and the units it uses, T35_MATH among them).
PAS_SRC  := $(wildcard ../pascal_ref/t35*.pas ../pascal_ref/*.inc)

.PHONY: all clean
all: $(OUT)/peers_rust $(OUT)/peers_pascal $(OUT)/peers_pascal_o3 $(OUT)/peers_kdl

$(OUT):
	mkdir -p $(OUT)

$(OUT)/peers_rust: c/peers_t35.c c/peers.h $(RUSTLIB) | $(OUT)
	$(CC) $(CFLAGS) $(INC) c/peers_t35.c $(RUSTLIB) -lm -lpthread -ldl -o $@

# The Pascal library, once per flag set, each in its own unit directory.
$(OUT)/pas_ref/libt35_peers_lib.so: pascal/t35_peers_lib.pas $(PAS_SRC) | $(OUT)
	rm -rf $(OUT)/pas_ref && mkdir -p $(OUT)/pas_ref
	$(FPC) $(REF_FPCFLAGS) -FU$(OUT)/pas_ref -FE$(OUT)/pas_ref -Fu../pascal_ref pascal/t35_peers_lib.pas

$(OUT)/pas_o3/libt35_peers_lib.so: pascal/t35_peers_lib.pas $(PAS_SRC) | $(OUT)
	rm -rf $(OUT)/pas_o3 && mkdir -p $(OUT)/pas_o3
	$(FPC) $(O3_FPCFLAGS) -FU$(OUT)/pas_o3 -FE$(OUT)/pas_o3 -Fu../pascal_ref pascal/t35_peers_lib.pas

$(OUT)/peers_pascal: c/peers_t35.c c/peers.h $(OUT)/pas_ref/libt35_peers_lib.so
	$(CC) $(CFLAGS) -DPEERS_PASCAL $(INC) c/peers_t35.c -L$(OUT)/pas_ref -lt35_peers_lib \
	  -Wl,-rpath,$(abspath $(OUT))/pas_ref -lm -o $@

$(OUT)/peers_pascal_o3: c/peers_t35.c c/peers.h $(OUT)/pas_o3/libt35_peers_lib.so
	$(CC) $(CFLAGS) -DPEERS_PASCAL $(INC) c/peers_t35.c -L$(OUT)/pas_o3 -lt35_peers_lib \
	  -Wl,-rpath,$(abspath $(OUT))/pas_o3 -lm -o $@

$(OUT)/peers_kdl: kdl/peers_kdl.cpp c/peers.h | $(OUT)
	$(CXX) $(CXXFLAGS) $(INC) $$(pkg-config --cflags orocos-kdl) kdl/peers_kdl.cpp \
	  $$(pkg-config --libs orocos-kdl) -o $@

clean:
	rm -rf $(OUT)
