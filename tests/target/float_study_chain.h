/* Included twice by float_study.c with REAL = double / float (CX the
 * matching complex struct, SUFFIX the function-name suffix): a replica of
 * the library's per-sample front end (lib/dsp/frontend.c) and IIR
 * (lib/dsp/biquad.h), same operation order, so that the double instance
 * gives the library's bits and the float instance shows what
 * single-precision state would do. Create-time quantities (phasor table,
 * CIC weights, coefficients, exact anchors) come from the handle, in
 * double, rounded once to REAL. */
#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
#define CMUL CAT(cmul, SUFFIX)
#define FE CAT(frontend, SUFFIX)
#define IIR CAT(iir, SUFFIX)

static CX CMUL(CX a, CX b)
{
    CX r;
    r.re = a.re * b.re - a.im * b.im;
    r.im = a.re * b.im + a.im * b.re;
    return r;
}

/* the front end in REAL: CIC3 outputs y_b (converted to double exactly) */
static void FE(const mmg *h, const double *x, size_t nsamp, mmg_cplx *out)
{
    const mmg_frontend *fe0 = &h->fe;
    int n = fe0->n, j, s, kk;
    REAL acc[6][4], w[3][3], pc[4096], ps[4096], M[6];
    CX anchor, step, pend1, pend2, P[3], y;
    mmg_u128 blk = mmg_u128_make(0, 0);
    size_t i, b = 0;

    for (j = 0; j < n; j++) {
        pc[j] = (REAL)fe0->pc[j];
        ps[j] = (REAL)fe0->ps[j];
    }
    for (s = 0; s < 3; s++)
        for (kk = 0; kk < 3; kk++)
            w[s][kk] = (REAL)fe0->w[s][kk];
    memset(acc, 0, sizeof(acc));
    anchor.re = (REAL)cos(-fe0->phi_d);
    anchor.im = (REAL)sin(-fe0->phi_d);
    step.re = (REAL)fe0->anchor_step.re;
    step.im = (REAL)fe0->anchor_step.im;
    pend1.re = pend1.im = pend2.re = pend2.im = 0;
    j = 0;
    for (i = 0; i < nsamp; i++) {
        int lane = j & 3;
        REAL xv = (REAL)x[i], dj = (REAL)j;
        REAL ur = xv * pc[j], ui = xv * ps[j];
        acc[0][lane] += ur;
        acc[1][lane] += ui;
        ur *= dj;
        ui *= dj;
        acc[2][lane] += ur;
        acc[3][lane] += ui;
        ur *= dj;
        ui *= dj;
        acc[4][lane] += ur;
        acc[5][lane] += ui;
        if (++j < n)
            continue;
        j = 0;
        for (kk = 0; kk < 6; kk++) {
            M[kk] = (acc[kk][0] + acc[kk][1]) + (acc[kk][2] + acc[kk][3]);
            acc[kk][0] = acc[kk][1] = acc[kk][2] = acc[kk][3] = 0;
        }
        for (s = 0; s < 3; s++) {
            CX q;
            q.re = w[s][0] * M[0] + w[s][1] * M[2] + w[s][2] * M[4];
            q.im = w[s][0] * M[1] + w[s][1] * M[3] + w[s][2] * M[5];
            P[s] = CMUL(q, anchor);
        }
        y.re = pend1.re + P[0].re;
        y.im = pend1.im + P[0].im;
        pend1.re = pend2.re + P[1].re;
        pend1.im = pend2.im + P[1].im;
        pend2 = P[2];
        blk = mmg_u128_add(blk, fe0->blk_inc);
        if ((b + 1) % MMG_FE_REANCHOR == 0) {
            double th = -(mmg_nco_angle(blk) + fe0->phi_d);
            anchor.re = (REAL)cos(th);
            anchor.im = (REAL)sin(th);
        } else {
            anchor = CMUL(anchor, step);
        }
        out[b] = mmg_c((double)y.re, (double)y.im);
        b++;
    }
}

/* the Butterworth cascade with state in REAL (transposed direct form II);
 * coefficients in REAL, or rounded to float and held in REAL (fcoef) */
static void IIR(const mmg *h, const mmg_cplx *in, size_t nout, int fcoef, mmg_cplx *out)
{
    const mmg_iir *d = &h->chain.iir;
    REAL w1[MMG_IIR_MAX_SECTIONS][2], w2[MMG_IIR_MAX_SECTIONS][2];
    REAL b0[MMG_IIR_MAX_SECTIONS], b1[MMG_IIR_MAX_SECTIONS], b2[MMG_IIR_MAX_SECTIONS];
    REAL a1[MMG_IIR_MAX_SECTIONS], a2[MMG_IIR_MAX_SECTIONS];
    size_t i;
    int k, ch;
    memset(w1, 0, sizeof(w1));
    memset(w2, 0, sizeof(w2));
#define COEF(v) (fcoef ? (REAL)(float)(v) : (REAL)(v))
    for (k = 0; k < d->sections; k++) {
        b0[k] = COEF(d->s[k].b0);
        b1[k] = COEF(d->s[k].b1);
        b2[k] = COEF(d->s[k].b2);
        a1[k] = COEF(d->s[k].a1);
        a2[k] = COEF(d->s[k].a2);
    }
#undef COEF
    for (i = 0; i < nout; i++) {
        REAL v[2];
        v[0] = (REAL)in[i].re;
        v[1] = (REAL)in[i].im;
        for (k = 0; k < d->sections; k++)
            for (ch = 0; ch < 2; ch++) {
                REAL x = v[ch];
                REAL y = b0[k] * x + w1[k][ch];
                w1[k][ch] = b1[k] * x - a1[k] * y + w2[k][ch];
                w2[k][ch] = b2[k] * x - a2[k] * y;
                v[ch] = y;
            }
        out[i] = mmg_c((double)v[0], (double)v[1]);
    }
}

#undef CMUL
#undef FE
#undef IIR
#undef CAT
#undef CAT2
