/* The modes of the distinct beams of one sweep, computed once each and
 * shared by its rows (rows that vary only the vehicle, the road or the TMD
 * need no new modal analysis). */
#ifndef VBIX_MODES_CACHE_H
#define VBIX_MODES_CACHE_H

#include <pthread.h>

#include "modes.h"

#define MODES_CACHE_SIZE 32

typedef struct {
	pthread_mutex_t lock;
	int n;    /* entries in use */
	int next; /* the entry replaced when full (oldest first) */
	modes *md[MODES_CACHE_SIZE];
} modes_cache;

/* An empty cache. */
void modes_cache_init(modes_cache *c);

/* Drops the cache's references (models holding one keep theirs). */
void modes_cache_clear(modes_cache *c);

/* The first n modes of beam in *out, a reference the caller releases with
 * modes_free: from c when it holds them, else computed (and kept in c).
 * c may be NULL (computed, not kept). Errors as modes_compute. */
int modes_cache_get(modes_cache *c, const modes_beam *beam, int n, modes **out, vbix_error *err);

#endif
