#include "modes_cache.h"

void modes_cache_init(modes_cache *c)
{
	pthread_mutex_init(&c->lock, NULL);
	c->n = c->next = 0;
}

void modes_cache_clear(modes_cache *c)
{
	for (int i = 0; i < c->n; i++)
		modes_free(c->md[i]);
	c->n = c->next = 0;
	pthread_mutex_destroy(&c->lock);
}

/* A reference to the entry matching beam and n, or NULL; c locked. */
static modes *lookup(modes_cache *c, const modes_beam *beam, int n)
{
	for (int i = 0; i < c->n; i++)
		if (modes_match(c->md[i], beam, n))
			return modes_ref(c->md[i]);
	return NULL;
}

int modes_cache_get(modes_cache *c, const modes_beam *beam, int n, modes **out, vbix_error *err)
{
	*out = NULL;
	if (!c)
		return modes_compute(beam, n, out, err);
	pthread_mutex_lock(&c->lock);
	modes *md = lookup(c, beam, n);
	pthread_mutex_unlock(&c->lock);
	if (md) {
		*out = md;
		return VBIX_OK;
	}
	/* computed unlocked, so the other workers keep running; when two
	 * compute the same beam, the first one kept wins */
	int rc = modes_compute(beam, n, &md, err);
	if (rc)
		return rc;
	pthread_mutex_lock(&c->lock);
	modes *kept = lookup(c, beam, n);
	if (kept) {
		modes_free(md);
		md = kept;
	} else {
		int slot;
		if (c->n < MODES_CACHE_SIZE) {
			slot = c->n++;
		} else {
			slot = c->next;
			c->next = (c->next + 1) % MODES_CACHE_SIZE;
			modes_free(c->md[slot]);
		}
		c->md[slot] = modes_ref(md);
	}
	pthread_mutex_unlock(&c->lock);
	*out = md;
	return VBIX_OK;
}
