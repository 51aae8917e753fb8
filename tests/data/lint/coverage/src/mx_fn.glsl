// mx_fn_color3 is not here.
void mx_fn_float(float in, out float result) { result = in; }
