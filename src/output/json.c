/* The JSON reader (json.h): recursive descent over the text, a tree of
 * malloc'd values. */
#include "json.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_DEPTH 32

typedef struct {
	const char *s, *end, *start;
	char *why;
	size_t size;
	int failed;
} parser;

static int fail(parser *p, const char *what)
{
	if (!p->failed)
		snprintf(p->why, p->size, "%s at byte %zu", what, (size_t)(p->s - p->start) + 1);
	p->failed = 1;
	return -1;
}

static void skip_ws(parser *p)
{
	while (p->s < p->end && (*p->s == ' ' || *p->s == '\t' || *p->s == '\n' || *p->s == '\r'))
		p->s++;
}

static int literal(parser *p, const char *word, json_value *v, json_type t)
{
	size_t n = strlen(word);
	if ((size_t)(p->end - p->s) < n || memcmp(p->s, word, n))
		return fail(p, "unexpected text");
	p->s += n;
	v->type = t;
	return 0;
}

static int is_digit(char c)
{
	return c >= '0' && c <= '9';
}

/* A number of JSON's grammar, converted by strtod. */
static int number(parser *p, json_value *v)
{
	const char *b = p->s, *c = p->s;
	if (c < p->end && *c == '-')
		c++;
	if (c < p->end && *c == '0')
		c++;
	else if (c < p->end && is_digit(*c))
		while (c < p->end && is_digit(*c))
			c++;
	else
		return fail(p, "a malformed number");
	if (c < p->end && *c == '.') {
		c++;
		if (c >= p->end || !is_digit(*c))
			return fail(p, "a malformed number");
		while (c < p->end && is_digit(*c))
			c++;
	}
	if (c < p->end && (*c == 'e' || *c == 'E')) {
		c++;
		if (c < p->end && (*c == '+' || *c == '-'))
			c++;
		if (c >= p->end || !is_digit(*c))
			return fail(p, "a malformed number");
		while (c < p->end && is_digit(*c))
			c++;
	}
	char buf[64];
	if ((size_t)(c - b) >= sizeof buf)
		return fail(p, "a number too long");
	memcpy(buf, b, (size_t)(c - b));
	buf[c - b] = '\0';
	v->type = JSON_NUMBER;
	v->number = strtod(buf, NULL);
	p->s = c;
	return 0;
}

static int hex4(parser *p, unsigned *out)
{
	if (p->end - p->s < 4)
		return fail(p, "a short \\u escape");
	unsigned u = 0;
	for (int i = 0; i < 4; i++) {
		char c = p->s[i];
		u <<= 4;
		if (is_digit(c))
			u |= (unsigned)(c - '0');
		else if (c >= 'a' && c <= 'f')
			u |= (unsigned)(c - 'a' + 10);
		else if (c >= 'A' && c <= 'F')
			u |= (unsigned)(c - 'A' + 10);
		else
			return fail(p, "a bad \\u escape");
	}
	p->s += 4;
	*out = u;
	return 0;
}

static size_t utf8(unsigned cp, char *o)
{
	if (cp < 0x80) {
		o[0] = (char)cp;
		return 1;
	}
	if (cp < 0x800) {
		o[0] = (char)(0xC0 | (cp >> 6));
		o[1] = (char)(0x80 | (cp & 0x3F));
		return 2;
	}
	if (cp < 0x10000) {
		o[0] = (char)(0xE0 | (cp >> 12));
		o[1] = (char)(0x80 | ((cp >> 6) & 0x3F));
		o[2] = (char)(0x80 | (cp & 0x3F));
		return 3;
	}
	o[0] = (char)(0xF0 | (cp >> 18));
	o[1] = (char)(0x80 | ((cp >> 12) & 0x3F));
	o[2] = (char)(0x80 | ((cp >> 6) & 0x3F));
	o[3] = (char)(0x80 | (cp & 0x3F));
	return 4;
}

/* A string at p->s (the opening quote) into a fresh *out. */
static int string(parser *p, char **out)
{
	p->s++;
	const char *b = p->s;
	while (p->s < p->end && *p->s != '"') /* the decoded text is never longer */
		p->s += *p->s == '\\' && p->s + 1 < p->end ? 2 : 1;
	if (p->s >= p->end)
		return fail(p, "an unterminated string");
	size_t len = (size_t)(p->s - b);
	char *o = malloc(len + 1);
	if (!o)
		return fail(p, "out of memory");
	p->s = b;
	size_t n = 0;
	while (*p->s != '"') {
		unsigned char c = (unsigned char)*p->s++;
		if (c < 0x20) {
			free(o);
			return fail(p, "a control character in a string");
		}
		if (c != '\\') {
			o[n++] = (char)c;
			continue;
		}
		char e = *p->s++;
		const char *simple = strchr("\"\\/bfnrt", e);
		if (e && simple) {
			static const char to[] = "\"\\/\b\f\n\r\t";
			o[n++] = to[simple - "\"\\/bfnrt"];
			continue;
		}
		unsigned cp, lo;
		if (e != 'u' || hex4(p, &cp)) {
			free(o);
			return fail(p, "a bad escape in a string");
		}
		if (cp >= 0xD800 && cp < 0xDC00) {
			if (p->end - p->s < 6 || p->s[0] != '\\' || p->s[1] != 'u' || (p->s += 2, hex4(p, &lo)) ||
			    lo < 0xDC00 || lo >= 0xE000) {
				free(o);
				return fail(p, "an unpaired surrogate in a string");
			}
			cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
		} else if ((cp >= 0xDC00 && cp < 0xE000) || cp == 0) {
			free(o);
			return fail(p, cp ? "an unpaired surrogate in a string" : "a NUL (\\u0000) in a string");
		}
		n += utf8(cp, o + n);
	}
	p->s++;
	o[n] = '\0';
	*out = o;
	return 0;
}

static void free_members(json_value *v)
{
	if (v->type == JSON_STRING)
		free(v->string);
	if (v->type == JSON_ARRAY || v->type == JSON_OBJECT) {
		for (size_t i = 0; i < v->n; i++) {
			free_members(&v->items[i]);
			if (v->keys)
				free(v->keys[i]);
		}
		free(v->items);
		free(v->keys);
	}
}

static int value(parser *p, json_value *v, int depth);

/* An array or object at p->s ('[' or '{'). */
static int container(parser *p, json_value *v, int depth)
{
	int obj = *p->s == '{';
	char close = obj ? '}' : ']';
	v->type = obj ? JSON_OBJECT : JSON_ARRAY;
	if (depth >= MAX_DEPTH)
		return fail(p, "nesting too deep");
	p->s++;
	skip_ws(p);
	if (p->s < p->end && *p->s == close) {
		p->s++;
		return 0;
	}
	size_t cap = 0;
	for (;;) {
		if (v->n == cap) {
			cap = cap ? 2 * cap : 8;
			json_value *items = realloc(v->items, cap * sizeof *items);
			if (items)
				v->items = items;
			char **keys = obj ? realloc(v->keys, cap * sizeof *keys) : NULL;
			if (keys)
				v->keys = keys;
			if (!items || (obj && !keys))
				return fail(p, "out of memory");
		}
		json_value *item = &v->items[v->n];
		memset(item, 0, sizeof *item);
		if (obj) {
			skip_ws(p);
			if (p->s >= p->end || *p->s != '"')
				return fail(p, "expected a key");
			if (string(p, &v->keys[v->n]))
				return -1;
			skip_ws(p);
			if (p->s >= p->end || *p->s != ':') {
				free(v->keys[v->n]);
				return fail(p, "expected ':'");
			}
			p->s++;
		}
		v->n++; /* counted now, so a failure below frees what it holds */
		if (value(p, item, depth + 1))
			return -1;
		skip_ws(p);
		if (p->s < p->end && *p->s == ',') {
			p->s++;
			continue;
		}
		if (p->s < p->end && *p->s == close) {
			p->s++;
			return 0;
		}
		return fail(p, obj ? "expected ',' or '}'" : "expected ',' or ']'");
	}
}

static int value(parser *p, json_value *v, int depth)
{
	skip_ws(p);
	if (p->s >= p->end)
		return fail(p, "unexpected end");
	switch (*p->s) {
	case '{':
	case '[':
		return container(p, v, depth);
	case '"':
		v->type = JSON_STRING;
		return string(p, &v->string);
	case 't':
		return literal(p, "true", v, JSON_TRUE);
	case 'f':
		return literal(p, "false", v, JSON_FALSE);
	case 'n':
		return literal(p, "null", v, JSON_NULL);
	default:
		return number(p, v);
	}
}

int json_parse(const char *text, size_t len, json_value **out, char *why, size_t size)
{
	parser p = {.s = text, .end = text + len, .start = text, .why = why, .size = size};
	*out = NULL;
	json_value *v = calloc(1, sizeof *v);
	if (!v) {
		snprintf(why, size, "out of memory");
		return -1;
	}
	int rc = value(&p, v, 0);
	if (!rc) {
		skip_ws(&p);
		if (p.s != p.end)
			rc = fail(&p, "text after the value");
	}
	if (rc) {
		json_free(v);
		return -1;
	}
	*out = v;
	return 0;
}

void json_free(json_value *v)
{
	if (!v)
		return;
	free_members(v);
	free(v);
}

const json_value *json_get(const json_value *v, const char *key)
{
	if (!v || v->type != JSON_OBJECT)
		return NULL;
	for (size_t i = 0; i < v->n; i++)
		if (!strcmp(v->keys[i], key))
			return &v->items[i];
	return NULL;
}
