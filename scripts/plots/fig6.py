"""Fig. 6: gap crossing: R1's error, A and A_prev; BJ command and angle; R1's joint angles.
CSV columns: time_s, error, A, A_prev, bj_command_deg, bj_angle_deg, tc_deg, ctr_deg, fti_deg, x_m."""
from common import args, column, plt, read_rows, save


def main():
    csv_path, png = args()
    rows = read_rows(csv_path)
    t = column(rows, "time_s")
    fig, axes = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    axes[0].plot(t, column(rows, "A"), label="A (stance integral)")
    axes[0].plot(t, column(rows, "A_prev"), label="A_prev (previous stance)")
    axes[0].set_ylabel("accumulated error A (a.u.)")
    err = axes[0].twinx()
    err.plot(t, column(rows, "error"), color="tab:gray", label="error ē (R1, right axis)",
             linewidth=0.7)
    err.set_ylabel("low-passed error ē (a.u.)")
    err.legend(loc="upper left", fontsize=8)
    axes[1].plot(t, column(rows, "bj_command_deg"), label="BJ command")
    axes[1].plot(t, column(rows, "bj_angle_deg"), label="BJ angle")
    axes[1].set_ylabel("backbone joint (deg)")
    for key, label in (("tc_deg", "TC"), ("ctr_deg", "CTr"), ("fti_deg", "FTi")):
        axes[2].plot(t, column(rows, key), label=f"R1 {label}")
    axes[2].set_ylabel("R1 joint angle (deg)")
    axes[2].set_xlabel("time (s)")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    save(fig, png)


if __name__ == "__main__":
    main()
