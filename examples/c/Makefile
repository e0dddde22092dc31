# The examples against an installed shimmy, through pkg-config:
#   make -C examples/c PKG_CONFIG_PATH=/where/shimmy/is/installed/lib/pkgconfig
# (a prefix outside the linker's search path also needs the library at run
# time: LD_LIBRARY_PATH, or LDFLAGS=-Wl,-rpath,PREFIX/lib)
PKG_CONFIG ?= pkg-config
CFLAGS     ?= -O2 -Wall -Wextra
EXAMPLES   := simulate critical cycles

all: $(EXAMPLES)

%: %.c
	$(CC) $(CFLAGS) $< $$($(PKG_CONFIG) --cflags --libs shimmy) $(LDFLAGS) -o $@

clean:
	rm -f $(EXAMPLES)

.PHONY: all clean
