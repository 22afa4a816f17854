#include "model/averaged.h"

void mmg_averaged_response(const mmg_sense *p, double phi_d, double F_r, double F_q,
                           mmg_cplx *dc, mmg_cplx *beat)
{
    double W = p->wd;
    double Delta = p->wm - 2.0 * W;
    double delta = (p->w0 * p->w0 - W * W) / (2.0 * W);
    double eps = p->w0 * p->w0 * p->m / (4.0 * W);
    double phi = p->phi_p + 2.0 * phi_d;
    mmg_cplx Fc = mmg_c(F_r / (2.0 * W), -F_q / (2.0 * W));
    mmg_cplx den1 = mmg_c(p->a, Delta - delta);
    mmg_cplx den0 = mmg_csub(mmg_c(p->a, delta), mmg_cdiv(mmg_c(eps * eps, 0.0), den1));
    mmg_cplx c0 = mmg_cdiv(mmg_cscale(Fc, -1.0), den0);
    mmg_cplx cm1 = mmg_cdiv(mmg_cmul(mmg_cscale(mmg_cexpi(phi), eps), mmg_cconj(c0)),
                            mmg_c(p->a, delta - Delta));
    *dc = mmg_cconj(c0);
    *beat = mmg_cconj(cm1);
}
