# geofig::base — what every module may use: the limits on user input
# (limits.h, listed in docs/limits.md), the one digest (digest.h), the one
# did-you-mean (closest_word.h), vector outlines
# as modules hand them on (outline.h), and whether
# the build runs under AddressSanitizer (sanitizers.h), GEOFIG_PROFILE's
# account of the whole process (process_profile.h). Header-only, no deps.
add_library(geofig_base INTERFACE)
add_library(geofig::base ALIAS geofig_base)
geofig_module_headers(geofig_base base)
