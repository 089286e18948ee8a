/* Tests of rt_output and the path writers built on it: what is replaced,
 * followed, written in place or refused, that nothing the writer did not
 * create is ever removed, and that two writers of one path always leave one
 * complete file. Work happens in $BUILD/test_output (or ./). The
 * POSIX file kinds (symlinks, FIFOs, modes, other users) need POSIX; where it
 * is missing only the portable checks at the end run (on Windows: replacing
 * a file, which rename() cannot, UTF-8 names, the directory part and the
 * name's length, and the device NUL). */
#if defined(__unix__) || defined(__unix) || (defined(__APPLE__) && defined(__MACH__))
#define _XOPEN_SOURCE 700
#define _FILE_OFFSET_BITS 64 /* readdir and stat on 32-bit hosts */
#define HAVE_POSIX 1
#else
#define HAVE_POSIX 0
#endif
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include "raytrace.h"
#include "check.h"
#define TEMP_FILE_PREFIX "test_output"
#include "temp_files.h"
#if HAVE_POSIX
#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#endif

#if HAVE_POSIX

static char dir[512];

/* "<dir>/<name>" in one of four rotating buffers. */
static const char *at(const char *name)
{
    static char buf[4][1024];
    static int next;
    char *p = buf[next++ % 4];
    sprintf(p, "%s/%.500s", dir, name);
    return p;
}

/* A w x h image whose every channel is distinct (so images of one size
 * written by different writers are told apart by `tag`). */
static rt_image picture(int w, int h, float tag)
{
    rt_image img;
    size_t i;
    CHECK_STATUS(rt_image_create(&img, w, h, NULL), RT_OK);
    for (i = 0; img.pixels && i < (size_t)w * (size_t)h * 3; i++)
        img.pixels[i] = tag + (float)i / 1024.0f;
    return img;
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    CHECK(f != NULL);
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

static bool has_text(const char *path, const char *text)
{
    char buf[256];
    size_t n;
    FILE *f = fopen(path, "rb");
    if (!f)
        return false;
    n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    return strcmp(buf, text) == 0;
}

/* The file holds exactly the PFM of img. */
static bool holds(const char *path, const rt_image *img)
{
    rt_image back;
    bool same;
    if (rt_image_read(path, &back, NULL) != RT_OK)
        return false;
    same = back.width == img->width && back.height == img->height &&
           memcmp(back.pixels, img->pixels, (size_t)img->width * (size_t)img->height * 3 * sizeof(float)) == 0;
    rt_image_free(&back);
    return same;
}

/* Removes every entry of dir (files, links, FIFOs, empty directories). */
static void clean_dir(void)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    if (!d)
        return;
    while ((e = readdir(d)) != NULL) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
            continue;
        if (unlink(at(e->d_name)) != 0)
            (void)rmdir(at(e->d_name));
    }
    closedir(d);
}

/* Number of entries in dir. */
static int entries(void)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    int n = 0;
    if (!d)
        return -1;
    while ((e = readdir(d)) != NULL)
        n += strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0;
    closedir(d);
    return n;
}

static void setup(void)
{
    const char *b = getenv("BUILD");
    sprintf(dir, "%.400s/test_output", b && *b ? b : ".");
    (void)mkdir(dir, 0755);
    clean_dir();
}

/* ---- tests ---- */

static void test_a_new_file_is_written_whole_and_no_temporary_is_left(void)
{
    rt_image img = picture(3, 2, 0.25f);
    clean_dir();
    CHECK_STATUS(rt_image_write_pfm(&img, at("new.pfm")), RT_OK);
    CHECK(holds(at("new.pfm"), &img));
    CHECK(entries() == 1);
    rt_image_free(&img);
}

static void test_check_creates_and_changes_nothing(void)
{
    rt_output o;
    clean_dir();
    write_text(at("old.ppm"), "old");
    CHECK_STATUS(rt_output_check(at("new.ppm"), &o), RT_OK);
    CHECK(!o.exists && o.kind == RT_OUTPUT_FILE);
    CHECK_STATUS(rt_output_check(at("old.ppm"), &o), RT_OK);
    CHECK(o.exists);
    CHECK(entries() == 1 && has_text(at("old.ppm"), "old"));
}

static void test_the_users_own_dot_tmp_files_are_never_touched(void)
{
    rt_image img = picture(3, 2, 0.5f);
    clean_dir();
    write_text(at("x.ppm.tmp"), "mine");
    write_text(at("victim"), "victim");
    CHECK(symlink("victim", at("y.ppm.tmp")) == 0);
    CHECK_STATUS(rt_image_write_pfm(&img, at("x.ppm")), RT_OK);
    CHECK_STATUS(rt_image_write_pfm(&img, at("y.ppm")), RT_OK);
    CHECK(has_text(at("x.ppm.tmp"), "mine"));
    CHECK(has_text(at("victim"), "victim"));
    CHECK(entries() == 5);
    rt_image_free(&img);
}

static void test_a_directory_at_the_output_path_is_refused_and_kept(void)
{
    rt_image img = picture(3, 2, 0.5f);
    rt_output o;
    struct stat st;
    clean_dir();
    CHECK(mkdir(at("d.ppm"), 0755) == 0);
    CHECK_STATUS(rt_image_write_ppm(&img, at("d.ppm"), RT_ENCODING_SRGB), RT_ERR_IO);
    CHECK_STATUS(rt_output_check(at("d.ppm"), &o), RT_ERR_IO);
    CHECK(o.sys_errno == EISDIR && o.why);
    CHECK(stat(at("d.ppm"), &st) == 0 && S_ISDIR(st.st_mode));
    CHECK(entries() == 1);
    rt_image_free(&img);
}

static void test_a_symlink_is_followed_and_stays_a_link(void)
{
    rt_image img = picture(3, 2, 0.75f);
    struct stat st;
    char link[64];
    ssize_t n;
    clean_dir();
    write_text(at("real.pfm"), "old");
    CHECK(symlink("real.pfm", at("a.pfm")) == 0);
    CHECK(symlink("a.pfm", at("b.pfm")) == 0); /* a chain of two */
    CHECK_STATUS(rt_image_write_pfm(&img, at("b.pfm")), RT_OK);
    CHECK(lstat(at("b.pfm"), &st) == 0 && S_ISLNK(st.st_mode));
    CHECK(lstat(at("a.pfm"), &st) == 0 && S_ISLNK(st.st_mode));
    n = readlink(at("b.pfm"), link, sizeof link - 1);
    CHECK(n == 5 && memcmp(link, "a.pfm", 5) == 0);
    CHECK(holds(at("real.pfm"), &img));
    CHECK(entries() == 3);
    /* a dangling link creates the file it names */
    CHECK(symlink("made.pfm", at("c.pfm")) == 0);
    CHECK_STATUS(rt_image_write_pfm(&img, at("c.pfm")), RT_OK);
    CHECK(lstat(at("c.pfm"), &st) == 0 && S_ISLNK(st.st_mode) && holds(at("made.pfm"), &img));
    rt_image_free(&img);
}

static void test_an_existing_file_keeps_its_permission_bits(void)
{
    static const unsigned modes[] = { 0600, 0640, 0604, 0660 };
    rt_image img = picture(3, 2, 1.0f);
    struct stat st;
    size_t i;
    clean_dir();
    for (i = 0; i < sizeof modes / sizeof modes[0]; i++) {
        write_text(at("m.pfm"), "old");
        CHECK(chmod(at("m.pfm"), (mode_t)modes[i]) == 0);
        CHECK_STATUS(rt_image_write_pfm(&img, at("m.pfm")), RT_OK);
        CHECK(stat(at("m.pfm"), &st) == 0 && (unsigned)(st.st_mode & 07777) == modes[i]);
        CHECK(holds(at("m.pfm"), &img));
    }
    rt_image_free(&img);
}

static void test_a_write_protected_file_is_refused_and_untouched(void)
{
    rt_image img = picture(3, 2, 1.0f);
    rt_output o;
    struct stat st;
    clean_dir();
    write_text(at("ro.pfm"), "keep");
    CHECK(chmod(at("ro.pfm"), 0444) == 0);
    CHECK_STATUS(rt_output_check(at("ro.pfm"), &o), RT_ERR_IO);
    CHECK(o.why && strstr(o.why, "write-protected"));
    CHECK_STATUS(rt_image_write_pfm(&img, at("ro.pfm")), RT_ERR_IO);
    CHECK(has_text(at("ro.pfm"), "keep") && stat(at("ro.pfm"), &st) == 0 && (st.st_mode & 07777) == 0444);
    CHECK(entries() == 1);
    rt_image_free(&img);
}

static void test_a_fifo_is_written_in_place_and_kept(void)
{
    rt_image img = picture(3, 2, 0.125f);
    struct stat st;
    unsigned char buf[4096];
    ssize_t n;
    int reader;
    FILE *out;
    clean_dir();
    CHECK(mkfifo(at("f.pfm"), 0644) == 0);
    /* a reader that is there before the writer (the 84-byte image fits the
     * FIFO's buffer, so one process can be both ends) */
    reader = open(at("f.pfm"), O_RDONLY | O_NONBLOCK);
    CHECK(reader >= 0);
    CHECK_STATUS(rt_image_write_pfm(&img, at("f.pfm")), RT_OK);
    n = reader >= 0 ? read(reader, buf, sizeof buf) : -1;
    if (reader >= 0)
        close(reader);
    CHECK(n == 84);
    out = fopen(at("got.pfm"), "wb");
    CHECK(out && n > 0 && fwrite(buf, 1, (size_t)n, out) == (size_t)n);
    if (out)
        fclose(out);
    CHECK(lstat(at("f.pfm"), &st) == 0 && S_ISFIFO(st.st_mode));
    CHECK(holds(at("got.pfm"), &img));
    CHECK(entries() == 2);
    rt_image_free(&img);
}

static void test_a_full_device_fails_as_io_and_stays_a_device(void)
{
    rt_image img = picture(64, 64, 0.5f);
    struct stat st;
    rt_output o;
    if (stat("/dev/full", &st) != 0 || !S_ISCHR(st.st_mode))
        return; /* no /dev/full here */
    CHECK_STATUS(rt_output_check("/dev/full", &o), RT_OK);
    CHECK(o.kind == RT_OUTPUT_STREAM);
    CHECK_STATUS(rt_image_write_pfm(&img, "/dev/full"), RT_ERR_IO);
    CHECK(stat("/dev/full", &st) == 0 && S_ISCHR(st.st_mode));
    rt_image_free(&img);
}

static void test_discard_removes_the_temporary_and_keeps_the_target(void)
{
    rt_output o;
    clean_dir();
    write_text(at("t.ppm"), "old");
    CHECK_STATUS(rt_output_open(&o, at("t.ppm")), RT_OK);
    CHECK(o.temp[0] != '\0' && o.file);
    CHECK(entries() == 2); /* the target and the temporary beside it */
    CHECK(fputs("new", o.file) >= 0);
    rt_output_discard(&o);
    CHECK(entries() == 1 && has_text(at("t.ppm"), "old"));
    rt_output_discard(&o); /* twice is harmless */
    CHECK_STATUS(rt_output_commit(&o), RT_ERR_INVALID_ARGUMENT);
}

/* Another user's file in a sticky directory cannot be renamed over: checked
 * with the effective user nobody (needs root to become it and come back). */
static void test_another_users_file_in_a_sticky_directory_is_refused(void)
{
    rt_output o;
    rt_status st;
    int err;
    if (geteuid() != 0)
        return;
    clean_dir();
    CHECK(chmod(dir, 01777) == 0);
    write_text(at("theirs.ppm"), "root");
    CHECK(chmod(at("theirs.ppm"), 0666) == 0);
    CHECK(seteuid(65534) == 0);
    st = rt_output_check(at("theirs.ppm"), &o);
    err = o.sys_errno;
    CHECK(seteuid(0) == 0);
    CHECK_STATUS(st, RT_ERR_IO);
    CHECK(err == EPERM && o.why && strstr(o.why, "sticky"));
    CHECK_STATUS(rt_output_check(at("theirs.ppm"), &o), RT_OK); /* its owner may */
    CHECK(has_text(at("theirs.ppm"), "root") && entries() == 1);
    CHECK(chmod(dir, 0755) == 0);
}

/* Two writers of one path, interleaved every way their steps can be (each
 * opens, writes, commits): both succeed, their temporaries never collide,
 * and the file is always the whole image of the one that committed last.
 * (tests/test_cli.sh runs 30 truly concurrent pairs of processes.) */
static void test_two_interleaved_writers_always_leave_one_complete_file(void)
{
    /* steps of writer a (0) and b (1) in order: open, write, commit */
    static const char *const orders[] = { "aaabbb", "aabbab", "ababab", "abbaab", "abbbaa", "baaabb",
                                          "babbaa", "bbaaba", "bbbaaa", "abbaba" };
    rt_image img[2];
    size_t i;
    int good = 0;
    img[0] = picture(40, 30, 0.25f);
    img[1] = picture(41, 31, 0.5f);
    clean_dir();
    for (i = 0; i < sizeof orders / sizeof orders[0]; i++) {
        rt_output o[2];
        int step[2] = { 0, 0 }, last = -1, ok = 1;
        const char *p;
        for (p = orders[i]; *p; p++) {
            int w = *p - 'a';
            switch (step[w]++) {
            case 0: ok = ok && rt_output_open(&o[w], at("same.pfm")) == RT_OK; break;
            case 1: ok = ok && rt_image_write_pfm_stream(&img[w], o[w].file) == RT_OK; break;
            default: ok = ok && rt_output_commit(&o[w]) == RT_OK; last = w; break;
            }
        }
        good += ok && last >= 0 && holds(at("same.pfm"), &img[last]) && entries() == 1;
        (void)unlink(at("same.pfm"));
    }
    CHECK(good == (int)(sizeof orders / sizeof orders[0]));
    rt_image_free(&img[0]);
    rt_image_free(&img[1]);
}

/* 30 pairs of processes write different images to one path at once: every
 * time, both succeed and the file is exactly one of the two images. Only
 * natively: forked children hang under some user-mode emulators (qemu-i386),
 * which make test names in $RUN. */
static void test_two_concurrent_processes_always_leave_one_complete_file(void)
{
    rt_image a = picture(40, 30, 0.25f), b = picture(41, 31, 0.5f);
    const char *run = getenv("RUN");
    int pair, good = 0;
    if (run && *run)
        return;
    clean_dir();
    for (pair = 0; pair < 30; pair++) {
        pid_t kids[2];
        int k, ok = 1;
        fflush(stdout);
        for (k = 0; k < 2; k++) {
            kids[k] = fork();
            if (kids[k] == 0)
                _exit(rt_image_write_pfm(k ? &b : &a, at("same.pfm")) == RT_OK ? 0 : 1);
        }
        for (k = 0; k < 2; k++) {
            int status = -1;
            ok = ok && kids[k] > 0 && waitpid(kids[k], &status, 0) == kids[k] && WIFEXITED(status) &&
                 WEXITSTATUS(status) == 0;
        }
        good += ok && (holds(at("same.pfm"), &a) || holds(at("same.pfm"), &b)) && entries() == 1;
        (void)unlink(at("same.pfm"));
    }
    CHECK(good == 30);
    rt_image_free(&a);
    rt_image_free(&b);
}

#endif /* HAVE_POSIX */

/* ---- portable: what holds on every platform (Windows included) ---- */

/* The first n bytes of the file at path (ASCII names) into buf; the count. */
static size_t file_head(const char *path, char *buf, size_t n)
{
    FILE *f = fopen(path, "rb");
    size_t got = 0;
    if (f) {
        got = fread(buf, 1, n, f);
        fclose(f);
    }
    return got;
}

/* A file is at path (found as rt_output finds it: on Windows also a file
 * that another handle holds open). */
static bool present(const char *path)
{
    rt_output o;
    return rt_output_check(path, &o) == RT_OK && o.exists;
}

static void test_an_existing_file_is_replaced_whole(void)
{
    const char *path = temp_path("replaced.ppm");
    FILE *f = fopen(path, "wb");
    rt_image img;
    char head[32];
    CHECK(f != NULL);
    if (!f)
        return;
    fputs("the user's old text, longer than nothing\n", f);
    fclose(f);
    CHECK_STATUS(rt_image_create(&img, 2, 1, NULL), RT_OK);
    if (!img.pixels)
        return;
    /* twice: a file the writer made itself is replaced too */
    CHECK_STATUS(rt_image_write_ppm(&img, path, RT_ENCODING_LINEAR), RT_OK);
    CHECK_STATUS(rt_image_write_ppm(&img, path, RT_ENCODING_LINEAR), RT_OK);
    CHECK(file_head(path, head, sizeof head) == 11 + 6 && memcmp(head, "P6\n2 1\n255\n", 11) == 0);
    remove(path);
    rt_image_free(&img);
}

static void test_a_directory_is_refused_everywhere(void)
{
    const char *d = getenv("BUILD");
    rt_output o;
    CHECK_STATUS(rt_output_check(d && *d ? d : ".", &o), RT_ERR_IO);
    CHECK(o.why != NULL);
}

static void test_discard_leaves_the_target_and_no_temporary(void)
{
    const char *path = temp_path("kept.txt");
    char temp[RT_OUTPUT_PATH_MAX + 1], head[8];
    rt_output o;
    FILE *f = fopen(path, "wb");
    CHECK(f != NULL);
    if (!f)
        return;
    fputs("kept", f);
    fclose(f);
    CHECK_STATUS(rt_output_open(&o, path), RT_OK);
    if (!o.file)
        return;
    memcpy(temp, o.temp, sizeof temp);
    fputs("new bytes", o.file);
    CHECK(present(temp));
    rt_output_discard(&o);
    CHECK(!present(temp));
    CHECK(file_head(path, head, sizeof head) == 4 && memcmp(head, "kept", 4) == 0);
    remove(path);
}

/* A UTF-8 name is written, found, replaced and read as itself (on Windows
 * through the wide-character calls). */
static void test_a_utf8_name_is_written_and_replaced(void)
{
    const char *path = temp_path("\xc3\xbc" "nic\xc3\xb6" "de \xe2\x9c\x93.ppm");
    rt_output o;
    rt_image img;
    CHECK_STATUS(rt_image_create(&img, 2, 1, NULL), RT_OK);
    if (!img.pixels)
        return;
    CHECK_STATUS(rt_image_write_ppm(&img, path, RT_ENCODING_LINEAR), RT_OK);
    CHECK_STATUS(rt_output_check(path, &o), RT_OK);
    CHECK(o.exists);
    CHECK_STATUS(rt_image_write_pfm(&img, path), RT_OK);
    rt_image_free(&img);
    /* and read back by the same name (the readers open it as the writer) */
    CHECK_STATUS(rt_image_read(path, &img, NULL), RT_OK);
    CHECK(img.pixels && img.width == 2 && img.height == 1);
    rt_image_free(&img);
}

/* The scratch file name in buf, for names temp_path would shorten. */
static const char *scratch(char *buf, size_t size, const char *name)
{
    const char *d = getenv("BUILD");
    snprintf(buf, size, "%s/%s", d && *d ? d : ".", name);
    return buf;
}

/* True if every lead byte of s has its continuation bytes, and no
 * continuation byte stands alone (enough to find a character cut in two). */
static bool whole_utf8(const char *s)
{
    const unsigned char *p = (const unsigned char *)s;
    while (*p) {
        int n = *p < 0x80 ? 0 : *p >= 0xF0 ? 3 : *p >= 0xE0 ? 2 : *p >= 0xC0 ? 1 : -1;
        if (n < 0)
            return false;
        for (p++; n > 0; n--, p++)
            if ((*p & 0xC0) != 0x80)
                return false;
    }
    return true;
}

static void test_a_missing_directory_and_empty_paths_are_refused(void)
{
    const char *file = temp_path("plain.txt");
    char path[600];
    rt_output o;
    FILE *f;
    CHECK_STATUS(rt_output_check(temp_path("no-such-dir/x.ppm"), &o), RT_ERR_IO);
    CHECK(o.sys_errno == ENOENT && o.why && strstr(o.why, "does not exist"));
    CHECK_STATUS(rt_output_check("", &o), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_output_check(NULL, &o), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_output_check(temp_path("x/"), &o), RT_ERR_IO);
    /* a file as the directory part */
    f = fopen(file, "wb");
    CHECK(f != NULL);
    if (f)
        fclose(f);
    snprintf(path, sizeof path, "%s/x.ppm", file);
    CHECK_STATUS(rt_output_check(path, &o), RT_ERR_IO);
    CHECK(o.sys_errno == ENOTDIR);
    CHECK(!present(temp_path("no-such-dir")) && !present(temp_path("x")));
    remove(file);
}

static void test_a_name_too_long_for_its_directory_is_refused_before_writing(void)
{
    char name[300], path[800], temp[RT_OUTPUT_PATH_MAX + 1];
    rt_output o;
    memset(name, 'n', 256);
    strcpy(name + 256, ".ppm");
    CHECK_STATUS(rt_output_check(scratch(path, sizeof path, name), &o), RT_ERR_IO);
    CHECK(o.sys_errno == ENAMETOOLONG);
    CHECK(!present(path));
    /* a name at the limit works, its temporary shortened to fit */
    memset(name, 'n', 255);
    name[255] = '\0';
    CHECK_STATUS(rt_output_open(&o, scratch(path, sizeof path, name)), RT_OK);
    if (!o.file)
        return;
    memcpy(temp, o.temp, sizeof temp);
    CHECK_STATUS(fputs("x", o.file) >= 0 && rt_output_commit(&o), RT_OK);
    CHECK(present(path) && !present(temp));
    remove(path);
}

/* A shortened temporary name ends on a whole UTF-8 character: 122 u-umlauts
 * (two bytes each) and ".ppm" are 248 bytes, whose temporary keeps 243
 * bytes of the name, which would end in half of the 122nd. */
static void test_a_shortened_temporary_name_is_whole_utf8(void)
{
    char name[300], path[800];
    rt_output o;
    int i;
    for (i = 0; i < 122; i++)
        memcpy(name + 2 * i, "\xc3\xbc", 2);
    strcpy(name + 244, ".ppm");
    CHECK_STATUS(rt_output_open(&o, scratch(path, sizeof path, name)), RT_OK);
    if (!o.file)
        return;
    CHECK(whole_utf8(o.temp));
    CHECK_STATUS(fputs("x", o.file) >= 0 && rt_output_commit(&o), RT_OK);
    CHECK(present(path));
    remove(path);
}

#ifdef _WIN32
/* Windows: the null device NUL is written where it is, not replaced. */
static void test_nul_is_written_in_place(void)
{
    rt_output o;
    CHECK_STATUS(rt_output_open(&o, "NUL"), RT_OK);
    CHECK(o.kind == RT_OUTPUT_STREAM && o.temp[0] == '\0');
    if (!o.file)
        return;
    CHECK(fputs("discarded", o.file) >= 0);
    CHECK_STATUS(rt_output_commit(&o), RT_OK);
}
#endif

int main(void)
{
#if HAVE_POSIX
    setup();
    RUN(test_a_new_file_is_written_whole_and_no_temporary_is_left);
    RUN(test_check_creates_and_changes_nothing);
    RUN(test_the_users_own_dot_tmp_files_are_never_touched);
    RUN(test_a_directory_at_the_output_path_is_refused_and_kept);
    RUN(test_a_symlink_is_followed_and_stays_a_link);
    RUN(test_an_existing_file_keeps_its_permission_bits);
    RUN(test_a_write_protected_file_is_refused_and_untouched);
    RUN(test_a_fifo_is_written_in_place_and_kept);
    RUN(test_a_full_device_fails_as_io_and_stays_a_device);
    RUN(test_discard_removes_the_temporary_and_keeps_the_target);
    RUN(test_another_users_file_in_a_sticky_directory_is_refused);
    RUN(test_two_interleaved_writers_always_leave_one_complete_file);
    RUN(test_two_concurrent_processes_always_leave_one_complete_file);
    clean_dir();
#endif
    RUN(test_an_existing_file_is_replaced_whole);
    RUN(test_a_directory_is_refused_everywhere);
    RUN(test_discard_leaves_the_target_and_no_temporary);
    RUN(test_a_utf8_name_is_written_and_replaced);
    RUN(test_a_missing_directory_and_empty_paths_are_refused);
    RUN(test_a_name_too_long_for_its_directory_is_refused_before_writing);
    RUN(test_a_shortened_temporary_name_is_whole_utf8);
#ifdef _WIN32
    RUN(test_nul_is_written_in_place);
#endif
    return check_summary("test_output");
}
