/* Error reporting for the vbix engine: every fallible call returns a status
 * code and, when given a vbix_error, a one-line message naming the cause. */
#ifndef VBIX_STATUS_H
#define VBIX_STATUS_H

typedef enum {
	VBIX_OK = 0,
	VBIX_EINPUT = 1,   /* a parameter or argument is out of range or malformed */
	VBIX_ENUMERIC = 2, /* the numerics failed (root not found, singular system, NaN) */
	VBIX_ENOMEM = 3,   /* an allocation failed */
	VBIX_ECANCEL = 4   /* the caller asked to stop (sweep cancellation) */
} vbix_status;

typedef struct {
	vbix_status code;
	char msg[320];
} vbix_error;

/* Records code and a printf-style message in err (which may be NULL) and
 * returns code, so callers can write `return vbix_fail(err, ...)`. */
int vbix_fail(vbix_error *err, vbix_status code, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

/* Clears err to VBIX_OK with an empty message. */
void vbix_error_clear(vbix_error *err);

#endif
