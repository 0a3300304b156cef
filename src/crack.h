/* Crack flexibility models: the non-dimensional flexibility
 * theta = E I / (K_t L) of an open crack of depth ratio delta = c/h. */
#ifndef VBIX_CRACK_H
#define VBIX_CRACK_H

/* Model names in enum vbix_crack_model order, NULL-terminated. */
extern const char *const vbix_crack_model_names[];

/* theta for the given model, depth ratio delta in [0, 1), beam depth h (m)
 * and span L (m); 0 for delta = 0. */
double vbix_crack_theta(int model, double delta, double h, double L);

#endif
