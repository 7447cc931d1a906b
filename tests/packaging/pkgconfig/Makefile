# Consumer of the installed pkg-config files (tools/ci-packaging.sh sets
# PKG_CONFIG_PATH / PKG_CONFIG_SYSROOT_DIR for a staged tree):
#   make -C tests/packaging/pkgconfig O=<out dir> [CL=1] [STATIC=1]
# STATIC=1 adds --static (Libs.private), for a tree with only the .a files.
CC ?= cc
PKG_CONFIG ?= pkg-config
O ?= .
SRC = ../src
PCFLAGS = $(if $(STATIC),--static)

all: $(O)/consumer $(if $(CL),$(O)/consumer_cl)

$(O)/consumer: $(SRC)/main.c $(SRC)/cube_check.h
	$(CC) -std=c99 -Wall -Werror $(CFLAGS) $$($(PKG_CONFIG) --cflags ccsmooth) -o $@ $(SRC)/main.c $$($(PKG_CONFIG) $(PCFLAGS) --libs ccsmooth)

$(O)/consumer_cl: $(SRC)/main_cl.c $(SRC)/cube_check.h
	$(CC) -std=c99 -Wall -Werror $(CFLAGS) $$($(PKG_CONFIG) --cflags ccsmooth_cl) -o $@ $(SRC)/main_cl.c $$($(PKG_CONFIG) $(PCFLAGS) --libs ccsmooth_cl)

.PHONY: all
