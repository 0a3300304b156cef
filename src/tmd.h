/* Tuning rules for a TMD on the first beam mode (MODEL.md section 4). */
#ifndef VBIX_TMD_H
#define VBIX_TMD_H

/* Rule names in enum vbix_tmd_rule order, NULL-terminated. */
extern const char *const vbix_tmd_rule_names[];

/* Damping rule names in enum vbix_tmd_damping order (without the numeric
 * choice), NULL-terminated. */
extern const char *const vbix_tmd_damping_names[];

/* Tuning ratio nu = omega_z / omega_1 for mass ratio mu and beam damping
 * ratio zeta under rule (enum vbix_tmd_rule); NaN if the rule's square root
 * has a negative argument. */
double vbix_tmd_nu(int rule, double mu, double zeta);

/* TMD damping ratio for mass ratio mu under rule (enum vbix_tmd_damping,
 * not VBIX_TMDDAMP_VALUE). */
double vbix_tmd_zeta(int rule, double mu);

#endif
