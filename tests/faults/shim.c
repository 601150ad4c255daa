/* Fault injection for saving, loaded with LD_PRELOAD.
 *
 *   TD_FAULT=CALL:ERRNO   make CALL fail with ERRNO; CALL is write, fsync,
 *                         close, rename or mkstemp; ERRNO is ENOSPC, EIO,
 *                         EACCES, EROFS, EDQUOT, EPERM or EFBIG.
 *   TD_FAULT=kill:POINT   SIGKILL the process at POINT of a save:
 *                         mid-write (half the text written), after-write,
 *                         after-fsync, before-rename or after-rename.
 *   TD_FAULT_FILE=GLOB    only calls on files whose name (the last part
 *                         of the path) matches; default ".*.??????", the
 *                         temporary files of td_preset_save, so that
 *                         reading the preset is never affected.  For
 *                         write, fsync and close the name is that of the
 *                         descriptor's file; for rename the old name.
 *   TD_FAULT_NTH=N        only the Nth matching call (from 1); default
 *                         every one.
 *   TD_FAULT_SHORT=1      write: a matching call before the failing one
 *                         writes half its bytes (a disk filling up).
 *   TD_FAULT_LOG=FILE     append a line for each fault injected, so that
 *                         a test can tell that the fault happened.
 *
 * Everything else passes through to the C library unchanged.  A close
 * that fails still closes, as on Linux. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <fnmatch.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>

ssize_t write(int fd, const void *buf, size_t n);
int fsync(int fd);
int close(int fd);
int rename(const char *from, const char *to);
int mkstemp(char *tmpl);
int mkstemp64(char *tmpl);

static const struct {
	const char *name;
	int value;
} errnames[] = {
	{ "ENOSPC", ENOSPC }, { "EIO", EIO }, { "EACCES", EACCES },
	{ "EROFS", EROFS }, { "EDQUOT", EDQUOT }, { "EPERM", EPERM },
	{ "EFBIG", EFBIG },
};

static const char *points[] = {
	"mid-write", "after-write", "after-fsync", "before-rename",
	"after-rename",
};

static struct {
	int ready;
	int active;        /* TD_FAULT set */
	char call[16];     /* the call to fail, or "kill" */
	int err;           /* the errno to fail with */
	char point[16];    /* with "kill" */
	const char *glob;
	long nth, seen;
	int shortw, shorted;
	const char *log;
} f;

static ssize_t (*real_write)(int, const void *, size_t);
static int (*real_fsync)(int);
static int (*real_close)(int);
static int (*real_rename)(const char *, const char *);
static int (*real_mkstemp)(char *);
static int (*real_mkstemp64)(char *);

static void
say(const char *a, const char *b)
{
	if (!real_write)
		real_write = (ssize_t (*)(int, const void *, size_t))
		    dlsym(RTLD_NEXT, "write");
	(void)!real_write(2, a, strlen(a));
	(void)!real_write(2, b, strlen(b));
	(void)!real_write(2, "\n", 1);
}

static void
bad_setting(const char *why, const char *what)
{
	say("truckdyn fault shim: ", why);
	say("  ", what);
	_exit(125);
}

static void *
sym(const char *name)
{
	void *p = dlsym(RTLD_NEXT, name);

	if (!p)
		bad_setting("symbol not found in the C library:", name);
	return p;
}

static void
setup(void)
{
	const char *s, *colon;
	size_t cl;

	if (f.ready)
		return;
	f.ready = 1;
	real_write = (ssize_t (*)(int, const void *, size_t))sym("write");
	real_fsync = (int (*)(int))sym("fsync");
	real_close = (int (*)(int))sym("close");
	real_rename = (int (*)(const char *, const char *))sym("rename");
	real_mkstemp = (int (*)(char *))sym("mkstemp");
	real_mkstemp64 = (int (*)(char *))dlsym(RTLD_NEXT, "mkstemp64");
	s = getenv("TD_FAULT");
	if (!s || !*s)
		return;
	colon = strchr(s, ':');
	cl = colon ? (size_t)(colon - s) : 0;
	if (!colon || cl == 0 || cl >= sizeof(f.call))
		bad_setting("TD_FAULT must be CALL:ERRNO or kill:POINT, got", s);
	memcpy(f.call, s, cl);
	f.call[cl] = '\0';
	if (strcmp(f.call, "kill") == 0) {
		for (size_t i = 0; i < sizeof(points) / sizeof(points[0]); i++)
			if (strcmp(colon + 1, points[i]) == 0)
				snprintf(f.point, sizeof(f.point), "%s", points[i]);
		if (!f.point[0])
			bad_setting("unknown kill point:", colon + 1);
	} else {
		if (strcmp(f.call, "write") && strcmp(f.call, "fsync") &&
		    strcmp(f.call, "close") && strcmp(f.call, "rename") &&
		    strcmp(f.call, "mkstemp"))
			bad_setting("unknown call:", f.call);
		for (size_t i = 0; i < sizeof(errnames) / sizeof(errnames[0]); i++)
			if (strcmp(colon + 1, errnames[i].name) == 0)
				f.err = errnames[i].value;
		if (!f.err)
			bad_setting("unknown errno name:", colon + 1);
	}
	f.glob = getenv("TD_FAULT_FILE");
	if (!f.glob || !*f.glob)
		f.glob = ".*.??????";
	f.nth = getenv("TD_FAULT_NTH") ? atol(getenv("TD_FAULT_NTH")) : 0;
	f.shortw = getenv("TD_FAULT_SHORT") && atoi(getenv("TD_FAULT_SHORT"));
	f.log = getenv("TD_FAULT_LOG");
	f.active = 1;
}

static const char *
base_name(const char *p)
{
	const char *s = strrchr(p, '/');
	return s ? s + 1 : p;
}

/* The path of a descriptor's file, or "" (a pipe, a terminal). */
static void
fd_path(int fd, char *buf, size_t size)
{
	char link[64];
	ssize_t n;

	snprintf(link, sizeof(link), "/proc/self/fd/%d", fd);
	n = readlink(link, buf, size - 1);
	buf[n > 0 ? n : 0] = '\0';
}

static void
log_fault(const char *what, const char *path)
{
	FILE *lf;

	if (!f.log)
		return;
	lf = fopen(f.log, "a");
	if (!lf)
		return;
	fprintf(lf, "%s %s %s\n", what, f.point[0] ? f.point :
	    strerrorname_np(f.err) ? strerrorname_np(f.err) : "?", path);
	fclose(lf);
}

/* Whether this call, on this file, is the one to act on. */
static int
hit(const char *call, const char *path)
{
	setup();
	if (!f.active || strcmp(f.call, call) != 0)
		return 0;
	if (fnmatch(f.glob, base_name(path), 0) != 0)
		return 0;
	f.seen++;
	return f.nth == 0 || f.seen == f.nth;
}

static int
fail(const char *call, const char *path)
{
	log_fault(call, path);
	errno = f.err;
	return -1;
}

static void
kill_at(const char *point, const char *path)
{
	if (strcmp(f.point, point) != 0 || !hit("kill", path))
		return;
	log_fault("kill", path);
	kill(getpid(), SIGKILL);
	for (;;)
		pause();
}

ssize_t
write(int fd, const void *buf, size_t n)
{
	char path[4096];

	setup();
	if (!f.active)
		return real_write(fd, buf, n);
	fd_path(fd, path, sizeof(path));
	if (strcmp(f.call, "kill") == 0) {
		if (strcmp(f.point, "mid-write") == 0 && n > 1 &&
		    fnmatch(f.glob, base_name(path), 0) == 0) {
			(void)!real_write(fd, buf, n / 2);
			kill_at("mid-write", path);
		}
		{
			ssize_t w = real_write(fd, buf, n);
			kill_at("after-write", path);
			return w;
		}
	}
	if (!hit("write", path))
		return real_write(fd, buf, n);
	if (f.shortw && !f.shorted && n > 1) {
		f.shorted = 1;
		f.seen--; /* the failing call is the next one */
		log_fault("short-write", path);
		return real_write(fd, buf, n / 2);
	}
	return fail("write", path);
}

int
fsync(int fd)
{
	char path[4096];
	int r;

	setup();
	if (!f.active)
		return real_fsync(fd);
	fd_path(fd, path, sizeof(path));
	if (hit("fsync", path))
		return fail("fsync", path);
	r = real_fsync(fd);
	kill_at("after-fsync", path);
	return r;
}

int
close(int fd)
{
	char path[4096];

	setup();
	if (!f.active)
		return real_close(fd);
	fd_path(fd, path, sizeof(path));
	if (hit("close", path)) {
		real_close(fd);
		return fail("close", path);
	}
	return real_close(fd);
}

int
rename(const char *from, const char *to)
{
	int r;

	setup();
	if (!f.active)
		return real_rename(from, to);
	if (hit("rename", from))
		return fail("rename", from);
	kill_at("before-rename", from);
	r = real_rename(from, to);
	kill_at("after-rename", from);
	return r;
}

static int
make_temp(int (*fn)(char *), char *tmpl)
{
	setup();
	if (f.active && hit("mkstemp", tmpl))
		return fail("mkstemp", tmpl);
	return fn(tmpl);
}

int
mkstemp(char *tmpl)
{
	setup();
	return make_temp(real_mkstemp, tmpl);
}

int
mkstemp64(char *tmpl)
{
	setup();
	return make_temp(real_mkstemp64 ? real_mkstemp64 : real_mkstemp, tmpl);
}
