/* shimmy.h: the umbrella header of the shimmy library. */
#ifndef SHIMMY_SHIMMY_H
#define SHIMMY_SHIMMY_H

#include "shimmy/boundary.h"
#include "shimmy/continuation.h"
#include "shimmy/csv.h"
#include "shimmy/gear5d.h"
#include "shimmy/landing.h"
#include "shimmy/linear.h"
#include "shimmy/model.h"
#include "shimmy/model_ext.h"
#include "shimmy/ode.h"
#include "shimmy/orbit.h"
#include "shimmy/params.h"
#include "shimmy/simulate.h"
#include "shimmy/somieski.h"
#include "shimmy/status.h"
#include "shimmy/study.h"
#include "shimmy/study_boundary.h"
#include "shimmy/study_continue.h"
#include "shimmy/study_critical.h"
#include "shimmy/study_cycles.h"
#include "shimmy/study_df.h"
#include "shimmy/study_eig.h"
#include "shimmy/sweep.h"

#endif
