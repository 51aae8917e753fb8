void mx_lay_float(float in, out float result)
{
    result = in;
}
