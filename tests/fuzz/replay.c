/* Runs a fuzz target without libFuzzer: every file named on the command
 * line, or every file in a named directory, is passed once to
 * LLVMFuzzerTestOneInput. Used by the normal test suite (suite 'fuzz') to
 * replay the seed corpora and tests/fuzz/regressions/<target>/, and to
 * reproduce a finding under a debugger or valgrind. An invariant failure
 * aborts, so the test fails. */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int run_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    uint8_t *buf = NULL;
    size_t len = 0, cap = 0, got;
    if (!f) { perror(path); return -1; }
    do {
        if (len == cap) {
            size_t ncap = cap ? 2 * cap : 4096;
            uint8_t *nb = (uint8_t *)realloc(buf, ncap);
            if (!nb) { free(buf); fclose(f); return -1; }
            buf = nb; cap = ncap;
        }
        got = fread(buf + len, 1, cap - len, f);
        len += got;
    } while (got > 0);
    fclose(f);
    /* An exactly sized copy, so that reads past the input are caught by
     * ASan or valgrind as they are under libFuzzer. */
    uint8_t *exact = (uint8_t *)malloc(len ? len : 1);
    if (!exact) { free(buf); return -1; }
    if (len) memcpy(exact, buf, len);
    free(buf);
    LLVMFuzzerTestOneInput(exact, len);
    free(exact);
    return 0;
}

static int cmp(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

int main(int argc, char **argv)
{
    long files = 0;
    for (int i = 1; i < argc; ++i) {
        struct stat st;
        if (stat(argv[i], &st) != 0) { perror(argv[i]); return 1; }
        if (!S_ISDIR(st.st_mode)) {
            if (run_file(argv[i]) != 0) return 1;
            ++files;
            continue;
        }
        DIR *d = opendir(argv[i]);
        if (!d) { perror(argv[i]); return 1; }
        char **names = NULL;
        size_t n = 0, cap = 0;
        struct dirent *de;
        while ((de = readdir(d)) != NULL) {
            if (de->d_name[0] == '.') continue;  /* ., .., .gitkeep */
            if (n == cap) {
                cap = cap ? 2 * cap : 64;
                char **nn = (char **)realloc(names, cap * sizeof *names);
                if (!nn) return 1;
                names = nn;
            }
            size_t l = strlen(argv[i]) + strlen(de->d_name) + 2;
            names[n] = (char *)malloc(l);
            snprintf(names[n], l, "%s/%s", argv[i], de->d_name);
            ++n;
        }
        closedir(d);
        if (n) qsort(names, n, sizeof *names, cmp);  /* reproducible order */
        for (size_t k = 0; k < n; ++k) {
            struct stat fs;
            if (stat(names[k], &fs) == 0 && S_ISREG(fs.st_mode)) {
                if (run_file(names[k]) != 0) return 1;
                ++files;
            }
            free(names[k]);
        }
        free(names);
    }
    printf("replayed %ld input(s)\n", files);
    return 0;
}
