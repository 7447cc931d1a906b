#!/bin/sh
# Fails when a static library or linked image references an allocator, the
# printf family, or stdio/POSIX file functions (issue 6: the core must not
# allocate or pull in stdio). With --no-double, also double-precision
# arithmetic helpers and double libm functions (a real=float firmware on a
# single-precision FPU must not need them).
# Usage: check-core-symbols.sh [--nm NM] [--no-double] FILE...
set -eu
NM=nm
NODOUBLE=0
while [ $# -gt 0 ]; do
    case $1 in
        --nm) NM=$2; shift 2;;
        --no-double) NODOUBLE=1; shift;;
        --) shift; break;;
        -*) echo "usage: $0 [--nm NM] [--no-double] FILE..." >&2; exit 2;;
        *) break;;
    esac
done
[ $# -gt 0 ] || { echo "usage: $0 [--nm NM] [--no-double] FILE..." >&2; exit 2; }

# Exact names (with and without newlib's _..._r and glibc's __..._chk forms).
ALLOC='malloc calloc realloc free memalign aligned_alloc posix_memalign valloc pvalloc reallocarray sbrk _sbrk'
PRINTF='printf fprintf sprintf snprintf vprintf vfprintf vsprintf vsnprintf asprintf vasprintf dprintf vdprintf
iprintf fiprintf siprintf sniprintf asiprintf viprintf vfiprintf vsiprintf vsniprintf vasiprintf
scanf fscanf sscanf vscanf vfscanf vsscanf'
FILES='fopen fdopen freopen fclose fread fwrite fflush fseek fseeko ftell ftello rewind fgets fgetc getc getchar
gets fputs fputc putc putchar puts ungetc setvbuf setbuf perror remove rename tmpfile tmpnam
open close read write lseek creat unlink fstat stat isatty'
EXITS='exit abort __assert_func __assert_fail __assert'
DOUBLE_LIBM='sqrt frexp ldexp fmax fmin copysign fabs floor ceil round trunc cos sin tan atan atan2 acos asin
pow exp exp2 log log2 log10 hypot cbrt fmod modf scalbn'

names=""
for w in $ALLOC $PRINTF $FILES $EXITS; do
    names="$names $w _${w}_r __${w}_chk"
done
pattern=$(printf '%s\n' $names | sort -u | sed 's/^/^/; s/$/$/' | paste -sd'|' -)
if [ "$NODOUBLE" = 1 ]; then
    dpat=$(printf '%s\n' $DOUBLE_LIBM | sed 's/^/^/; s/$/$/' | paste -sd'|' -)
    # ARM EABI double helpers (__aeabi_dadd, __aeabi_f2d, __aeabi_i2d, ...)
    # and libgcc's generic ones (__adddf3, __extendsfdf2, ...).
    pattern="$pattern|$dpat|^__aeabi_d|^__aeabi_[a-z0-9]+2d\$|^__[a-z]*df[a-z]*[0-9]*\$"
fi

status=0
for f in "$@"; do
    [ -e "$f" ] || { echo "check-core-symbols: $f: no such file" >&2; exit 2; }
    # Every symbol name, defined or referenced (an image that links one in
    # defines it; a library that needs one references it).
    hits=$("$NM" -A "$f" 2>/dev/null | awk '{print $1 " " $NF}' | awk -v pat="$pattern" '
        { n = split($2, parts, "@"); name = parts[1]; if (name ~ pat) print $1 " " name }' | sort -u)
    if [ -n "$hits" ]; then
        echo "check-core-symbols: $f: forbidden symbols:"
        printf '%s\n' "$hits" | sed 's/^/  /'
        status=1
    else
        count=$("$NM" -A "$f" 2>/dev/null | wc -l)
        echo "check-core-symbols: $f: clean ($count symbols checked$( [ "$NODOUBLE" = 1 ] && echo ', no double arithmetic'))"
    fi
done
exit $status
