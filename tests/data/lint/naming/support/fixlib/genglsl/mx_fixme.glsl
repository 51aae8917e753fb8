void mx_fixme_float(float in, out float result)
{
    result = in * 2.0;
}
