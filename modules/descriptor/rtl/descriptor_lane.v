// One steered BRIEF test of the descriptor engine (descriptor_engine.v instantiates T of them):
// the test's two pattern points rotated by the feature's sin/cos and rounded to pixels, the two
// RB3 read ports and the comparison. Every lane is the same module with the same parameters,
// which lets Yosys synthesize one lane and count the engine as T of it (-noflatten).
//   stage 1 the four products per point (x cos, y s, x s, y cos; CW x (F+2)-bit multipliers)
//   stage 2 the two sums, rounding and the shift by F: the pixel offsets, as window addresses
//   stage 3 the two read ports (window-to-byte multiplexers) and the comparison, into `bit`
`default_nettype none
module descriptor_lane #(
    parameter integer F  = 14,
    parameter integer H  = 15,
    parameter integer CW = 5
) (
    input  wire                         clk,
    input  wire                         paper_polarity,  // of stage 3: bit = I(A) >= I(B), else <
    input  wire signed [F+1:0]          s,               // sin, or -sin for descriptor.rotation = paper
    input  wire signed [F+1:0]          cos_q,
    input  wire [4*CW-1:0]              points,          // x1, y1, x2, y2 (x1 lowest)
    input  wire [8*(2*H+1)*(2*H+1)-1:0] window,          // RB3: pixel (dx, dy) is byte (dy+H)*(2H+1) + dx+H
    output reg                          bit_out
);
    localparam integer W  = 2 * H + 1;
    localparam integer PW = CW + F + 2;               // a product's bits
    localparam integer AW = $clog2(W * W);

    wire signed [PW:0] half = 1 <<< (F - 1);
    reg [AW-1:0] addr2 [0:1];
    genvar p;
    generate
        for (p = 0; p < 2; p = p + 1) begin : point  // A, then B
            wire signed [CW-1:0] x = points[2*CW*p +: CW];
            wire signed [CW-1:0] y = points[2*CW*p + CW +: CW];
            reg signed [PW-1:0] xc1, ys1, xs1, yc1;
            always @(posedge clk) begin
                xc1 <= x * cos_q;
                ys1 <= y * s;
                xs1 <= x * s;
                yc1 <= y * cos_q;
            end
            wire signed [PW:0] sx = xc1 - ys1 + half;
            wire signed [PW:0] sy = xs1 + yc1 + half;
            wire signed [PW:0] dx = sx >>> F, dy = sy >>> F;
            /* verilator lint_off WIDTH */         // sign-extended to the integer H, W
            /* verilator lint_off UNUSEDSIGNAL */  // an in-window address has AW bits
            wire signed [31:0] a = (dy + H) * W + dx + H;
            /* verilator lint_on UNUSEDSIGNAL */
            /* verilator lint_on WIDTH */
            always @(posedge clk) addr2[p] <= a[AW-1:0];
        end
    endgenerate

    wire [7:0] a = window[8*addr2[0] +: 8], b = window[8*addr2[1] +: 8];
    always @(posedge clk) bit_out <= paper_polarity ? a >= b : a < b;
endmodule
`default_nettype wire
