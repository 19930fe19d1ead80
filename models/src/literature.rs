//! Published human-body models from the literature.

use humanvib::human_model;

// Written once, in the model file that `humanvib modes FILE` also reads.
human_model!(file = "../examples/models/fairley-griffin-1989.hvm");
