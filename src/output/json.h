/* A small JSON reader (RFC 8259) for the files vbix reads back: sweep
 * shards (sweep_jsonl.h). The whole text becomes a tree of values; numbers
 * are doubles (strtod, so LC_NUMERIC must be "C", as the front-ends set it),
 * strings are decoded to UTF-8. Front-end code, not engine. */
#ifndef VBIX_JSON_H
#define VBIX_JSON_H

#include <stddef.h>

typedef enum { JSON_NULL, JSON_FALSE, JSON_TRUE, JSON_NUMBER, JSON_STRING, JSON_ARRAY, JSON_OBJECT } json_type;

typedef struct json_value json_value;
struct json_value {
	json_type type;
	double number;     /* NUMBER */
	char *string;      /* STRING: decoded, NUL-terminated (a \u0000 is refused) */
	size_t n;          /* ARRAY, OBJECT: number of elements */
	json_value *items; /* ARRAY, OBJECT: the n values, in order */
	char **keys;       /* OBJECT: the n keys, in order */
};

/* Parses text[0..len) (one value, whitespace around it allowed; nesting at
 * most 32 deep) into *out. Returns 0, or -1 with *out NULL and why (size
 * bytes) saying what is wrong and at which byte (1-based). */
int json_parse(const char *text, size_t len, json_value **out, char *why, size_t size);

/* Releases a tree from json_parse (NULL is fine). */
void json_free(json_value *v);

/* The member key of object v (the first one of that name), or NULL (also
 * when v is not an object). */
const json_value *json_get(const json_value *v, const char *key);

#endif
